//! Sequences of C ABI calls on handles of every kind in both precisions.
//!
//! An input is a sequence of operations, each on the `double` or the `float`
//! API (`ops.rs`, compiled once per precision): create a handle (heap or
//! caller storage, from presets or perturbed parameters), end one (the right
//! way or the wrong way), or call any entry point with arguments from the
//! input and handles from the pool, now and then NULL, ended, or of another
//! kind or precision. At the end every live handle is ended, which must
//! succeed.

use super::bytes::Bytes;
use super::pool::Pool;

/// The `double` API.
pub mod f64_ops {
    pub use crate::drivers::double_api::*;
    /// The scalar of this API.
    pub type Real = f64;
    /// Whether this is the `float` API.
    pub const F32: bool = false;
    include!("ops.rs");
}

/// The `float` API.
pub mod f32_ops {
    pub use crate::drivers::float_api::*;
    /// The scalar of this API.
    pub type Real = f32;
    /// Whether this is the `float` API.
    pub const F32: bool = true;
    include!("ops.rs");
}

/// Most operations of one input (keeps an input's run time bounded).
pub const MAX_OPS: usize = 64;

/// Runs the calls `data` describes; returns how many ABI calls were made.
pub fn run(data: &[u8]) -> usize {
    let mut b = Bytes::new(data);
    let mut pool = Pool::default();
    let mut calls = f64_ops::seed(&mut pool) + f32_ops::seed(&mut pool);
    let mut ops = 0;
    while !b.done() && ops < MAX_OPS {
        ops += 1;
        calls += if b.u8() & 1 == 0 {
            f64_ops::op(&mut b, &mut pool)
        } else {
            f32_ops::op(&mut b, &mut pool)
        };
    }
    // Every live handle ends cleanly, the right way for its origin.
    for e in pool.entries.iter_mut().filter(|e| e.live) {
        if e.f32 {
            f32_ops::end(e);
        } else {
            f64_ops::end(e);
        }
        calls += 1;
    }
    calls
}
