//! Ended and freed handles, deterministically (issue 11: the tag store before
//! the deallocation was removed by the optimiser, so a double free aborted the
//! process and calls on freed handles returned `EAPF_OK`).
//!
//! The global allocator of this test never reuses freed memory (it leaks it,
//! contents untouched), so what a call on a freed handle reads is exactly what
//! `eapf_xxx_free` left there: the promise that the tag is cleared is checked
//! without luck. Meaningful in optimised builds (where the old plain store
//! vanished): `tests/test_ffi.py` also runs it with `--release`. Every kind of
//! handle, both precisions, heap and caller storage.
#![allow(unsafe_code)]

use eapf::controller::*;
use eapf::float::{controller::*, model::*, planner::*, plant::*, scene::*, trajectory::*};
use eapf::model::*;
use eapf::planner::*;
use eapf::plant::*;
use eapf::scene::*;
use eapf::status::eapf_status_t::{self, *};
use eapf::trajectory::*;
use eapf::Code;
use std::alloc::{GlobalAlloc, Layout, System};
use std::ffi::c_void;
use std::hint::black_box;
use std::ptr::{null, null_mut};

/// Allocates from the system, never frees: freed memory keeps its last contents.
struct Quarantine;

unsafe impl GlobalAlloc for Quarantine {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, _ptr: *mut u8, _layout: Layout) {}
}

#[global_allocator]
static ALLOCATOR: Quarantine = Quarantine;

const GOAL: [f64; 7] = [1.5, -0.8, 0.5, -0.9, 0.6, 0.3, -0.4];

/// Storage for one handle, aligned for every handle.
#[repr(C, align(16))]
struct Storage([u8; 65536]);

macro_rules! check_kind {
    ($real:ty, $storage_fn:ident, $new:expr, $init:expr, $free:ident, $deinit:ident,
     $query:expr) => {{
        // Heap: free once, then the freed pointer is refused, every time.
        let mut h = null_mut();
        assert_eq!(unsafe { $new(&mut h) }, EAPF_OK);
        assert_eq!(unsafe { black_box($free)(h) }, EAPF_OK);
        for _ in 0..3 {
            assert_eq!(
                unsafe { black_box($free)(h) },
                EAPF_ERR_BAD_HANDLE,
                "double free"
            );
            assert_eq!(unsafe { black_box($deinit)(h) }, EAPF_ERR_BAD_HANDLE);
            assert_eq!($query(h), EAPF_ERR_BAD_HANDLE, "call on a freed handle");
        }
        // Caller storage: deinit once, then refused until initialised again.
        let mut s = Box::new(Storage([0; 65536]));
        let (mut size, mut align) = (0usize, 0usize);
        assert_eq!(unsafe { $storage_fn(&mut size, &mut align) }, EAPF_OK);
        assert!(size <= s.0.len() && align <= 16);
        let mem = s.0.as_mut_ptr().cast::<c_void>();
        let mut h = null_mut();
        assert_eq!(unsafe { $init(mem, size, &mut h) }, EAPF_OK);
        assert_eq!(h.cast::<c_void>(), mem);
        assert_eq!($query(h), EAPF_OK);
        assert_eq!(unsafe { black_box($deinit)(h) }, EAPF_OK);
        assert_eq!(unsafe { black_box($deinit)(h) }, EAPF_ERR_BAD_HANDLE);
        assert_eq!(unsafe { black_box($free)(h) }, EAPF_ERR_BAD_HANDLE);
        assert_eq!($query(h), EAPF_ERR_BAD_HANDLE);
        assert_eq!(
            unsafe { $init(mem, size, &mut h) },
            EAPF_OK,
            "storage reusable"
        );
        assert_eq!($query(h), EAPF_OK);
        assert_eq!(unsafe { black_box($free)(h) }, EAPF_ERR_INVALID_STATE);
        assert_eq!(unsafe { black_box($deinit)(h) }, EAPF_OK);
    }};
}

fn model64() -> *mut eapf_model_t {
    let mut m = null_mut();
    assert_eq!(unsafe { eapf_model_new_gen3(&mut m) }, EAPF_OK);
    m
}

fn model32() -> *mut eapf_model_f32_t {
    let mut m = null_mut();
    assert_eq!(unsafe { eapf_model_new_gen3_f32(&mut m) }, EAPF_OK);
    m
}

#[test]
fn freed_and_ended_handles_are_refused_double() {
    let m = model64();
    let q = [0.1f64; 7];
    let mut cfg: eapf_planner_config_t = unsafe { std::mem::zeroed() };
    assert_eq!(
        unsafe { eapf_planner_config_preset(m, Code::raw(0), &mut cfg) },
        EAPF_OK
    );
    let g = [25.0f64; 7];
    let pts = [0.2f64; 70];

    check_kind!(
        f64,
        eapf_model_storage,
        |h: &mut *mut eapf_model_t| eapf_model_new_gen3(h),
        |s, n, h: &mut *mut eapf_model_t| eapf_model_init_gen3(s, n, h),
        eapf_model_free,
        eapf_model_deinit,
        |h: *mut eapf_model_t| {
            let mut pose = [7.0f64; 16];
            let st = unsafe { eapf_model_ee_pose(h, q.as_ptr(), 7, pose.as_mut_ptr(), 16) };
            if st != EAPF_OK {
                assert_eq!(pose, [7.0; 16], "output written on error");
            }
            st
        }
    );
    check_kind!(
        f64,
        eapf_scene_storage,
        |h: &mut *mut eapf_scene_t| eapf_scene_new_paper(h),
        |s, n, h: &mut *mut eapf_scene_t| eapf_scene_init_paper(s, n, h),
        eapf_scene_free,
        eapf_scene_deinit,
        |h: *mut eapf_scene_t| {
            let (mut a, mut b) = (99usize, 99usize);
            let st = unsafe { eapf_scene_counts(h, &mut a, &mut b) };
            if st != EAPF_OK {
                assert_eq!((a, b), (99, 99));
            }
            st
        }
    );
    check_kind!(
        f64,
        eapf_planner_storage,
        |h: &mut *mut eapf_planner_t| eapf_planner_new(
            m,
            &cfg,
            Code::raw(0),
            GOAL.as_ptr(),
            7,
            q.as_ptr(),
            7,
            h
        ),
        |s, n, h: &mut *mut eapf_planner_t| eapf_planner_init(
            s,
            n,
            m,
            &cfg,
            Code::raw(0),
            GOAL.as_ptr(),
            7,
            q.as_ptr(),
            7,
            h
        ),
        eapf_planner_free,
        eapf_planner_deinit,
        |h: *mut eapf_planner_t| {
            let mut steps = 99u32;
            unsafe {
                eapf_planner_get_state(h, null_mut(), 0, null_mut(), 0, null_mut(), &mut steps)
            }
        }
    );
    check_kind!(
        f64,
        eapf_controller_storage,
        |h: &mut *mut eapf_controller_t| eapf_controller_new(g.as_ptr(), 7, g.as_ptr(), 7, 1, h),
        |s, n, h: &mut *mut eapf_controller_t| eapf_controller_init(
            s,
            n,
            g.as_ptr(),
            7,
            g.as_ptr(),
            7,
            1,
            h
        ),
        eapf_controller_free,
        eapf_controller_deinit,
        |h: *mut eapf_controller_t| {
            let mut out: eapf_controller_output_t = unsafe { std::mem::zeroed() };
            unsafe {
                eapf_controller_step(
                    h,
                    m,
                    q.as_ptr(),
                    7,
                    q.as_ptr(),
                    7,
                    q.as_ptr(),
                    7,
                    q.as_ptr(),
                    7,
                    q.as_ptr(),
                    7,
                    &mut out,
                )
            }
        }
    );
    check_kind!(
        f64,
        eapf_plant_storage,
        |h: &mut *mut eapf_plant_t| eapf_plant_new(m, q.as_ptr(), 7, q.as_ptr(), 7, null(), h),
        |s, n, h: &mut *mut eapf_plant_t| eapf_plant_init(
            s,
            n,
            m,
            q.as_ptr(),
            7,
            q.as_ptr(),
            7,
            null(),
            h
        ),
        eapf_plant_free,
        eapf_plant_deinit,
        |h: *mut eapf_plant_t| {
            let mut t = 99.0f64;
            unsafe { eapf_plant_get_state(h, null_mut(), 0, null_mut(), 0, &mut t) }
        }
    );
    check_kind!(
        f64,
        eapf_trajectory_storage,
        |h: &mut *mut eapf_trajectory_t| eapf_trajectory_new(1.0, pts.as_ptr(), 70, h),
        |s, n, h: &mut *mut eapf_trajectory_t| eapf_trajectory_init(s, n, 1.0, pts.as_ptr(), 70, h),
        eapf_trajectory_free,
        eapf_trajectory_deinit,
        |h: *mut eapf_trajectory_t| {
            let mut d = 99.0f64;
            unsafe { eapf_trajectory_duration(h, &mut d) }
        }
    );
    assert_eq!(unsafe { eapf_model_free(m) }, EAPF_OK);
}

#[test]
fn freed_and_ended_handles_are_refused_float() {
    let m = model32();
    let q = [0.1f32; 7];
    let mut cfg: eapf_planner_config_f32_t = unsafe { std::mem::zeroed() };
    assert_eq!(
        unsafe { eapf_planner_config_preset_f32(m, Code::raw(0), &mut cfg) },
        EAPF_OK
    );
    let goal = GOAL.map(|x| x as f32);
    let g = [25.0f32; 7];
    let pts = [0.2f32; 70];
    check_kind!(
        f32,
        eapf_model_storage_f32,
        |h: &mut *mut eapf_model_f32_t| eapf_model_new_gen3_f32(h),
        |s, n, h: &mut *mut eapf_model_f32_t| eapf_model_init_gen3_f32(s, n, h),
        eapf_model_free_f32,
        eapf_model_deinit_f32,
        |h: *mut eapf_model_f32_t| {
            let mut j = [7.0f32; 42];
            unsafe { eapf_model_ee_jacobian_f32(h, q.as_ptr(), 7, j.as_mut_ptr(), 42) }
        }
    );
    check_kind!(
        f32,
        eapf_scene_storage_f32,
        |h: &mut *mut eapf_scene_f32_t| eapf_scene_new_f32(h),
        |s, n, h: &mut *mut eapf_scene_f32_t| eapf_scene_init_f32(s, n, h),
        eapf_scene_free_f32,
        eapf_scene_deinit_f32,
        |h: *mut eapf_scene_f32_t| unsafe { eapf_scene_clear_obstacles_f32(h) }
    );
    check_kind!(
        f32,
        eapf_planner_storage_f32,
        |h: &mut *mut eapf_planner_f32_t| eapf_planner_new_f32(
            m,
            &cfg,
            Code::raw(0),
            goal.as_ptr(),
            7,
            q.as_ptr(),
            7,
            h
        ),
        |s, n, h: &mut *mut eapf_planner_f32_t| eapf_planner_init_f32(
            s,
            n,
            m,
            &cfg,
            Code::raw(0),
            goal.as_ptr(),
            7,
            q.as_ptr(),
            7,
            h
        ),
        eapf_planner_free_f32,
        eapf_planner_deinit_f32,
        |h: *mut eapf_planner_f32_t| unsafe {
            eapf_planner_sync_f32(h, q.as_ptr(), 7, q.as_ptr(), 7)
        }
    );
    check_kind!(
        f32,
        eapf_controller_storage_f32,
        |h: &mut *mut eapf_controller_f32_t| eapf_controller_new_f32(
            g.as_ptr(),
            7,
            g.as_ptr(),
            7,
            0,
            h
        ),
        |s, n, h: &mut *mut eapf_controller_f32_t| eapf_controller_init_f32(
            s,
            n,
            g.as_ptr(),
            7,
            g.as_ptr(),
            7,
            0,
            h
        ),
        eapf_controller_free_f32,
        eapf_controller_deinit_f32,
        |h: *mut eapf_controller_f32_t| {
            let mut out: eapf_controller_output_f32_t = unsafe { std::mem::zeroed() };
            unsafe {
                eapf_controller_step_f32(
                    h,
                    m,
                    q.as_ptr(),
                    7,
                    q.as_ptr(),
                    7,
                    q.as_ptr(),
                    7,
                    q.as_ptr(),
                    7,
                    q.as_ptr(),
                    7,
                    &mut out,
                )
            }
        }
    );
    check_kind!(
        f32,
        eapf_plant_storage_f32,
        |h: &mut *mut eapf_plant_f32_t| eapf_plant_new_f32(
            m,
            q.as_ptr(),
            7,
            q.as_ptr(),
            7,
            null(),
            h
        ),
        |s, n, h: &mut *mut eapf_plant_f32_t| eapf_plant_init_f32(
            s,
            n,
            m,
            q.as_ptr(),
            7,
            q.as_ptr(),
            7,
            null(),
            h
        ),
        eapf_plant_free_f32,
        eapf_plant_deinit_f32,
        |h: *mut eapf_plant_f32_t| {
            let tau = [0.0f32; 7];
            unsafe { eapf_plant_step_f32(h, tau.as_ptr(), 7, 0.001) }
        }
    );
    check_kind!(
        f32,
        eapf_trajectory_storage_f32,
        |h: &mut *mut eapf_trajectory_f32_t| eapf_trajectory_new_f32(1.0, pts.as_ptr(), 70, h),
        |s, n, h: &mut *mut eapf_trajectory_f32_t| eapf_trajectory_init_f32(
            s,
            n,
            1.0,
            pts.as_ptr(),
            70,
            h
        ),
        eapf_trajectory_free_f32,
        eapf_trajectory_deinit_f32,
        |h: *mut eapf_trajectory_f32_t| {
            let mut d = 99.0f32;
            unsafe { eapf_trajectory_duration_f32(h, &mut d) }
        }
    );
    assert_eq!(unsafe { eapf_model_free_f32(m) }, EAPF_OK);
}

/// The status type is what the header says: 4 bytes, `EAPF_OK` = 0.
#[test]
fn status_is_a_u32() {
    assert_eq!(std::mem::size_of::<eapf_status_t>(), 4);
    assert_eq!(EAPF_OK as u32, 0);
}
