//! Computed-torque control.
#![allow(unsafe_code)] // `#[no_mangle]` exports; pointer access is in `args` and `handle`

use crate::args::*;
use crate::code::{c_enum, Code};
use crate::handle::*;
use crate::model::{eapf_model_t, EapfModel};
use crate::status::{eapf_status_t, guard, Res};
use crate::{Prec, EAPF_DOF};
use core::ffi::c_void;
use eapf_core::control::{ComputedTorque, CtcGains, CtcState, IntegralAction, JointReference};
use eapf_core::{ArmData, Real};

/// Gain presets (`eapf_controller_gains_preset`).
#[repr(u32)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum eapf_gains_preset_t {
    /// The paper's APF run: K_p 25, K_d 10 (Section VI).
    EAPF_GAINS_PRESET_PAPER_APF = 0,
    /// The paper's E-APF run: K_p 49, K_d 11.2 (Section VI).
    EAPF_GAINS_PRESET_PAPER_EAPF = 1,
}
c_enum!(eapf_gains_preset_t {
    EAPF_GAINS_PRESET_PAPER_APF,
    EAPF_GAINS_PRESET_PAPER_EAPF,
});

/// The result of one computed-torque step.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct EapfControllerOutput<T> {
    /// Joint torques to apply (after saturation when enabled), N·m.
    pub tau: [T; EAPF_DOF],
    /// Torques the law asked for before saturation, N·m.
    pub tau_unsaturated: [T; EAPF_DOF],
    /// Bit i set when joint i was saturated.
    pub saturated: u32,
}
/// Controller output, `double`.
pub type eapf_controller_output_t = EapfControllerOutput<f64>;
/// Controller output, `float`.
pub type eapf_controller_output_f32_t = EapfControllerOutput<f32>;

/// A computed-torque controller (opaque): gains, saturation, the optional
/// integral action with its state, and its own dynamics workspace.
pub struct EapfController<T> {
    _opaque: [u8; 0],
    _marker: core::marker::PhantomData<(*mut T, core::marker::PhantomPinned)>,
}
impl_handle!(EapfController => ControllerState, 0xEA9F_0500);
/// Controller handle, `double`.
pub type eapf_controller_t = EapfController<f64>;
/// Controller handle, `float`.
pub type eapf_controller_f32_t = EapfController<f32>;

/// What a controller handle holds.
pub(crate) struct ControllerState<T: Real> {
    ctc: ComputedTorque<T, EAPF_DOF>,
    data: ArmData<T, EAPF_DOF>,
    /// The integral of the position error (zero while the action is off).
    state: CtcState<T, EAPF_DOF>,
    /// Control period the integral advances by per step, s.
    period: T,
}

pub(crate) fn make_controller<T: Prec>(
    kp: *const T,
    kp_len: usize,
    kd: *const T,
    kd_len: usize,
    saturate: u8,
) -> Res<ControllerState<T>> {
    let gains = CtcGains {
        kp: read_q(kp, kp_len)?,
        kd: read_q(kd, kd_len)?,
    };
    Ok(ControllerState {
        ctc: ComputedTorque::new(gains, flag(saturate))?,
        data: ArmData::new(),
        state: CtcState::new(),
        period: T::lit(1e-3),
    })
}

pub(crate) fn set_integral<T: Prec>(
    c: *mut EapfController<T>,
    enabled: u8,
    ki: *const T,
    ki_len: usize,
    limit: *const T,
    limit_len: usize,
    period: T,
) -> eapf_status_t {
    guard(|| {
        let c = handle(c)?;
        let ki = read_q(ki, ki_len)?;
        let limit = read_q(limit, limit_len)?;
        finite(period)?;
        if period <= T::zero() {
            return Err(eapf_status_t::EAPF_ERR_OUT_OF_RANGE);
        }
        let ctc = c.ctc.with_integral(IntegralAction {
            enabled: flag(enabled),
            ki,
            limit,
        })?;
        c.ctc = ctc;
        c.period = period;
        c.state.reset();
        Ok(())
    })
}

pub(crate) fn integral_preset<T: Prec>(
    kp: *const T,
    kp_len: usize,
    kd: *const T,
    kd_len: usize,
    ki: *mut T,
    ki_len: usize,
    limit: *mut T,
    limit_len: usize,
) -> eapf_status_t {
    guard(|| {
        let gains = CtcGains {
            kp: read_q(kp, kp_len)?,
            kd: read_q(kd, kd_len)?,
        };
        gains.validate()?;
        let ki = Out::<T, EAPF_DOF>::new(ki, ki_len)?;
        let limit = Out::<T, EAPF_DOF>::new(limit, limit_len)?;
        let ia = IntegralAction::for_gains(&gains);
        let (ki, limit) = (ki.ready(ia.ki.into())?, limit.ready(ia.limit.into())?);
        ki.write();
        limit.write();
        Ok(())
    })
}

pub(crate) fn get_integral<T: Prec>(
    c: *const EapfController<T>,
    z: *mut T,
    z_len: usize,
) -> eapf_status_t {
    guard(|| {
        let c = handle_ref(c)?;
        let out = Out::<T, EAPF_DOF>::new(z, z_len)?;
        out.ready((*c.state.integral()).into())?.write();
        Ok(())
    })
}

pub(crate) fn reset_integral<T: Prec>(c: *mut EapfController<T>) -> eapf_status_t {
    guard(|| {
        handle(c)?.state.reset();
        Ok(())
    })
}

pub(crate) fn gains_preset<T: Prec>(
    preset: Code<eapf_gains_preset_t>,
    kp: *mut T,
    kp_len: usize,
    kd: *mut T,
    kd_len: usize,
) -> eapf_status_t {
    guard(|| {
        let preset = preset.get()?;
        let kp = Out::<T, EAPF_DOF>::new(kp, kp_len)?;
        let kd = Out::<T, EAPF_DOF>::new(kd, kd_len)?;
        let g = match preset {
            eapf_gains_preset_t::EAPF_GAINS_PRESET_PAPER_APF => {
                CtcGains::<T, EAPF_DOF>::paper_apf()
            }
            eapf_gains_preset_t::EAPF_GAINS_PRESET_PAPER_EAPF => CtcGains::paper_eapf(),
        };
        let (kp, kd) = (kp.ready(g.kp.into())?, kd.ready(g.kd.into())?);
        kp.write();
        kd.write();
        Ok(())
    })
}

pub(crate) fn ctc_step<T: Prec>(
    c: *mut EapfController<T>,
    m: *const EapfModel<T>,
    q: *const T,
    q_len: usize,
    qd: *const T,
    qd_len: usize,
    q_ref: *const T,
    q_ref_len: usize,
    qd_ref: *const T,
    qd_ref_len: usize,
    qdd_ref: *const T,
    qdd_ref_len: usize,
    out: *mut EapfControllerOutput<T>,
) -> eapf_status_t {
    guard(|| {
        let c = handle(c)?;
        let m = handle_ref(m)?;
        let q = read_q(q, q_len)?;
        let qd = read_q(qd, qd_len)?;
        let reference = JointReference {
            q: read_q(q_ref, q_ref_len)?,
            qd: read_q(qd_ref, qd_ref_len)?,
            qdd: read_q(qdd_ref, qdd_ref_len)?,
        };
        let out = OutOne::new(out)?;
        let o = c.ctc.step_with_state(
            &m.model,
            &mut c.data,
            &mut c.state,
            &q,
            &qd,
            &reference,
            c.period,
        )?;
        finite_result(o.tau.as_slice())?;
        finite_result(o.tau_unsaturated.as_slice())?;
        out.put(EapfControllerOutput {
            tau: o.tau.into(),
            tau_unsaturated: o.tau_unsaturated.into(),
            saturated: o.saturated,
        });
        Ok(())
    })
}

// ===================================================================== exports (double)
// Every `#[no_mangle]` function below has a `float` twin in `src/float/controller.rs`,
// generated by `ffi/gen`.

/// The preset gains (per joint K_p in 1/s², K_d in 1/s; 7 each).
#[no_mangle]
pub unsafe extern "C" fn eapf_controller_gains_preset(
    preset: Code<eapf_gains_preset_t>,
    kp: *mut f64,
    kp_len: usize,
    kd: *mut f64,
    kd_len: usize,
) -> eapf_status_t {
    gains_preset(preset, kp, kp_len, kd, kd_len)
}

/// Storage a controller handle needs: `*size` bytes aligned to `*align`.
#[no_mangle]
pub unsafe extern "C" fn eapf_controller_storage(
    size: *mut usize,
    align: *mut usize,
) -> eapf_status_t {
    guard(|| storage_of::<eapf_controller_t>(size, align))
}

/// A computed-torque controller `τ = M(q)(q̈_d + K_p e + K_d ė) + C q̇ + G`
/// (one RNEA pass) in caller storage, gains `kp` (1/s²), `kd` (1/s), 7 each,
/// finite and ≥ 0; `saturate` ≠ 0 clamps torques to the model's effort limits.
#[no_mangle]
pub unsafe extern "C" fn eapf_controller_init(
    storage: *mut c_void,
    storage_size: usize,
    kp: *const f64,
    kp_len: usize,
    kd: *const f64,
    kd_len: usize,
    saturate: u8,
    controller: *mut *mut eapf_controller_t,
) -> eapf_status_t {
    guard(|| {
        init_in(storage, storage_size, controller, || {
            make_controller(kp, kp_len, kd, kd_len, saturate)
        })
    })
}

/// Sets the integral action (beyond the paper, whose law has none; off
/// after `_init`/`_new`): `enabled` ≠ 0 adds `K_i z` to the commanded
/// acceleration, `z ≈ ∫ (q_ref − q) dt` advanced by `period` s (> 0) per
/// `eapf_controller_step`, `|z_i|` clamped to `limit_i` (rad·s, > 0) and held
/// while joint i's torque is saturated the way its error pushes
/// (anti-windup). `ki` (1/s³, ≥ 0; stable with an exact model when
/// `K_i < K_p K_d`) and `limit`, 7 each. Resets `z` to zero.
/// `EAPF_ERR_NON_FINITE`, `EAPF_ERR_OUT_OF_RANGE`; on error nothing changes.
#[no_mangle]
pub unsafe extern "C" fn eapf_controller_set_integral(
    controller: *mut eapf_controller_t,
    enabled: u8,
    ki: *const f64,
    ki_len: usize,
    limit: *const f64,
    limit_len: usize,
    period: f64,
) -> eapf_status_t {
    set_integral(controller, enabled, ki, ki_len, limit, limit_len, period)
}

/// The project's integral action for the gains `kp`, `kd` (7 each):
/// `ki = kp·kd/20` (1/s³), `limit = 2` rad·s (`IntegralAction::for_gains`).
#[no_mangle]
pub unsafe extern "C" fn eapf_controller_integral_preset(
    kp: *const f64,
    kp_len: usize,
    kd: *const f64,
    kd_len: usize,
    ki: *mut f64,
    ki_len: usize,
    limit: *mut f64,
    limit_len: usize,
) -> eapf_status_t {
    integral_preset(kp, kp_len, kd, kd_len, ki, ki_len, limit, limit_len)
}

/// The integral `z` (rad·s, 7 values).
#[no_mangle]
pub unsafe extern "C" fn eapf_controller_get_integral(
    controller: *const eapf_controller_t,
    z: *mut f64,
    z_len: usize,
) -> eapf_status_t {
    get_integral(controller, z, z_len)
}

/// Resets the integral `z` to zero (e.g. before a new trajectory).
#[no_mangle]
pub unsafe extern "C" fn eapf_controller_reset_integral(
    controller: *mut eapf_controller_t,
) -> eapf_status_t {
    reset_integral(controller)
}

/// Ends a handle made by `eapf_controller_init`.
#[no_mangle]
pub unsafe extern "C" fn eapf_controller_deinit(
    controller: *mut eapf_controller_t,
) -> eapf_status_t {
    guard(|| deinit(controller))
}

/// Heap version of `eapf_controller_init` (std builds only).
#[cfg(feature = "std")]
#[no_mangle]
pub unsafe extern "C" fn eapf_controller_new(
    kp: *const f64,
    kp_len: usize,
    kd: *const f64,
    kd_len: usize,
    saturate: u8,
    controller: *mut *mut eapf_controller_t,
) -> eapf_status_t {
    guard(|| {
        new_boxed(controller, || {
            make_controller(kp, kp_len, kd, kd_len, saturate)
        })
    })
}

/// Frees a handle made by `eapf_controller_new` (std builds only).
#[cfg(feature = "std")]
#[no_mangle]
pub unsafe extern "C" fn eapf_controller_free(controller: *mut eapf_controller_t) -> eapf_status_t {
    guard(|| free_boxed(controller))
}

/// One control step for the measured state `q` (rad), `qd` (rad/s) and the
/// reference `q_ref` (rad), `qd_ref` (rad/s), `qdd_ref` (rad/s²); 7 each.
/// With integral action on (`eapf_controller_set_integral`) the law adds
/// `K_i z` and the integral `z` then advances by one control period; on
/// error it is unchanged.
#[no_mangle]
pub unsafe extern "C" fn eapf_controller_step(
    controller: *mut eapf_controller_t,
    model: *const eapf_model_t,
    q: *const f64,
    q_len: usize,
    qd: *const f64,
    qd_len: usize,
    q_ref: *const f64,
    q_ref_len: usize,
    qd_ref: *const f64,
    qd_ref_len: usize,
    qdd_ref: *const f64,
    qdd_ref_len: usize,
    output: *mut eapf_controller_output_t,
) -> eapf_status_t {
    ctc_step(
        controller,
        model,
        q,
        q_len,
        qd,
        qd_len,
        q_ref,
        q_ref_len,
        qd_ref,
        qd_ref_len,
        qdd_ref,
        qdd_ref_len,
        output,
    )
}
