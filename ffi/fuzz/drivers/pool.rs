//! The handles a fuzz input works on, of every kind and both precisions.

use super::bytes::Bytes;
use core::ffi::c_void;

/// The kinds of handle of the ABI.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// `eapf_model_t`
    Model,
    /// `eapf_scene_t`
    Scene,
    /// `eapf_planner_t`
    Planner,
    /// `eapf_controller_t`
    Controller,
    /// `eapf_plant_t`
    Plant,
    /// `eapf_trajectory_t`
    Trajectory,
}

/// Caller storage for one handle (every handle fits and 16 is enough alignment).
#[repr(C, align(16))]
pub struct Storage(pub [u8; STORAGE_BYTES]);
/// Bytes of [`Storage`].
pub const STORAGE_BYTES: usize = 32 * 1024;

/// One handle.
pub struct Entry {
    /// The handle pointer.
    pub ptr: *mut c_void,
    /// Its kind.
    pub kind: Kind,
    /// `float` (else `double`).
    pub f32: bool,
    /// Made by `_new` (else `_init` in `storage`).
    pub heap: bool,
    /// Not yet ended. An ended caller-storage handle stays in the pool (its
    /// memory is still ours), so calls on it are defined and must be refused.
    pub live: bool,
    /// The caller storage of an `_init` handle.
    pub storage: Option<Box<Storage>>,
}

/// How a handle argument was chosen.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Pick {
    /// A live handle of the right kind and precision.
    Right,
    /// NULL.
    Null,
    /// Another kind, the other precision, or ended: the call must not succeed.
    Wrong,
}

/// Every handle of one input; at most [`Pool::CAP`].
#[derive(Default)]
pub struct Pool {
    /// The handles.
    pub entries: Vec<Entry>,
}

impl Pool {
    /// Most handles held at once.
    pub const CAP: usize = 40;

    /// A handle for an argument of `kind`/`f32`: usually a live one of that
    /// kind and precision, sometimes NULL, sometimes any other entry.
    pub fn pick(&self, b: &mut Bytes, kind: Kind, f32: bool) -> (*mut c_void, Pick) {
        let choice = b.u8();
        if choice & 31 == 31 {
            return (core::ptr::null_mut(), Pick::Null);
        }
        if choice & 31 == 30 && !self.entries.is_empty() {
            let e = &self.entries[b.below(self.entries.len())];
            let right = e.live && e.kind == kind && e.f32 == f32;
            return (e.ptr, if right { Pick::Right } else { Pick::Wrong });
        }
        let right: Vec<&Entry> = self
            .entries
            .iter()
            .filter(|e| e.live && e.kind == kind && e.f32 == f32)
            .collect();
        if right.is_empty() {
            return (core::ptr::null_mut(), Pick::Null);
        }
        (right[b.below(right.len())].ptr, Pick::Right)
    }

    /// Whether another handle fits.
    pub fn has_room(&self) -> bool {
        self.entries.len() < Self::CAP
    }

    /// Adds a live handle.
    pub fn add(&mut self, ptr: *mut c_void, kind: Kind, f32: bool, storage: Option<Box<Storage>>) {
        self.entries.push(Entry {
            ptr,
            kind,
            f32,
            heap: storage.is_none(),
            live: true,
            storage,
        });
    }
}
