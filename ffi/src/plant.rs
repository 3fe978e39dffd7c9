//! The simulated arm (plant): RK4 integration of the model's forward dynamics.
#![allow(unsafe_code)] // `#[no_mangle]` exports; pointer access is in `args` and `handle`

use crate::args::*;
use crate::handle::*;
use crate::model::{eapf_model_t, EapfModel};
use crate::status::{eapf_status_t, eapf_status_t::*, guard, Res};
use crate::{Prec, EAPF_DOF};
use core::ffi::c_void;
use eapf_core::plant::{Plant, PlantConfig};
use eapf_core::Real;
use nalgebra::SVector;

/// Largest `dt` of one `eapf_plant_step`, s (bounds the substeps of one call).
pub const EAPF_MAX_PLANT_DT: f64 = 10.0;

/// Plant settings (model mismatch and integration).
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct EapfPlantConfig<T> {
    /// Largest internal RK4 step, s (> 0; default 0.001).
    pub max_step: T,
    /// Point-mass payload at the end effector, kg (≥ 0; default 0).
    pub payload_mass: T,
    /// Payload centre of mass in the end-effector frame, m.
    pub payload_com: [T; 3],
    /// Viscous friction per joint, N·m·s/rad (≥ 0; torque −b q̇).
    pub viscous_friction: [T; EAPF_DOF],
    /// Coulomb friction per joint, N·m (≥ 0; torque −f_c tanh(q̇ / v_s)).
    pub coulomb_friction: [T; EAPF_DOF],
    /// Velocity scale v_s of the smoothed Coulomb friction, rad/s (> 0).
    pub coulomb_velocity: T,
}
/// Plant configuration, `double`.
pub type eapf_plant_config_t = EapfPlantConfig<f64>;
/// Plant configuration, `float`.
pub type eapf_plant_config_f32_t = EapfPlantConfig<f32>;

/// The simulated arm (opaque): its own copy of the model (plus payload), state
/// and time.
pub struct EapfPlant<T> {
    _opaque: [u8; 0],
    _marker: core::marker::PhantomData<(*mut T, core::marker::PhantomPinned)>,
}
impl_handle!(EapfPlant => PlantState, 0xEA9F_0600);
/// Plant handle, `double`.
pub type eapf_plant_t = EapfPlant<f64>;
/// Plant handle, `float`.
pub type eapf_plant_f32_t = EapfPlant<f32>;

/// What a plant handle holds.
pub(crate) struct PlantState<T: Real> {
    plant: Plant<T, EAPF_DOF>,
}

pub(crate) fn plant_config_default<T: Prec>(out: *mut EapfPlantConfig<T>) -> eapf_status_t {
    guard(|| {
        let c = PlantConfig::<T, EAPF_DOF>::default();
        OutOne::new(out)?.put(EapfPlantConfig {
            max_step: c.max_step,
            payload_mass: c.payload_mass,
            payload_com: c.payload_com.into(),
            viscous_friction: c.viscous_friction.into(),
            coulomb_friction: c.coulomb_friction.into(),
            coulomb_velocity: c.coulomb_velocity,
        });
        Ok(())
    })
}

pub(crate) fn make_plant<T: Prec>(
    m: *const EapfModel<T>,
    q0: *const T,
    q0_len: usize,
    qd0: *const T,
    qd0_len: usize,
    config: *const EapfPlantConfig<T>,
) -> Res<PlantState<T>> {
    let m = handle_ref(m)?;
    let q0 = read_q(q0, q0_len)?;
    let qd0 = read_q(qd0, qd0_len)?;
    let cfg = if config.is_null() {
        PlantConfig::default()
    } else {
        let c = read_struct(config)?;
        // Non-finite values first (any field), then the core's range checks.
        all_finite(&[c.max_step, c.payload_mass, c.coulomb_velocity])?;
        all_finite(&c.payload_com)?;
        all_finite(&c.viscous_friction)?;
        all_finite(&c.coulomb_friction)?;
        PlantConfig {
            max_step: c.max_step,
            payload_mass: c.payload_mass,
            payload_com: c.payload_com.into(),
            payload_inertia: nalgebra::Matrix3::zeros(),
            viscous_friction: SVector::from(c.viscous_friction),
            coulomb_friction: SVector::from(c.coulomb_friction),
            coulomb_velocity: c.coulomb_velocity,
            ..PlantConfig::default()
        }
    };
    Ok(PlantState {
        plant: Plant::new(&m.model, q0, qd0, cfg)?,
    })
}

pub(crate) fn plant_step<T: Prec>(
    p: *mut EapfPlant<T>,
    tau: *const T,
    tau_len: usize,
    dt: T,
) -> eapf_status_t {
    guard(|| {
        let p = handle(p)?;
        let tau = read_q(tau, tau_len)?;
        finite(dt)?;
        if dt.as_f64() > EAPF_MAX_PLANT_DT
            || dt.as_f64() / p.plant.config().max_step.as_f64() > 1.0e5
        {
            return Err(EAPF_ERR_OUT_OF_RANGE);
        }
        p.plant.step(&tau, dt)?;
        Ok(())
    })
}

pub(crate) fn plant_get_state<T: Prec>(
    p: *const EapfPlant<T>,
    q: *mut T,
    q_len: usize,
    qd: *mut T,
    qd_len: usize,
    time: *mut T,
) -> eapf_status_t {
    guard(|| {
        let p = handle_ref(p)?;
        let q_out = out_opt::<T, EAPF_DOF>(q, q_len)?;
        let qd_out = out_opt::<T, EAPF_DOF>(qd, qd_len)?;
        let t_out = OutOne::optional(time)?;
        let q = ready_opt(q_out, (*p.plant.q()).into())?;
        let qd = ready_opt(qd_out, (*p.plant.qd()).into())?;
        let t = p.plant.time();
        finite_result(&[t])?;
        write_opt(q);
        write_opt(qd);
        if let Some(o) = t_out {
            o.put(t);
        }
        Ok(())
    })
}

pub(crate) fn plant_set_state<T: Prec>(
    p: *mut EapfPlant<T>,
    q: *const T,
    q_len: usize,
    qd: *const T,
    qd_len: usize,
    time: T,
) -> eapf_status_t {
    guard(|| {
        let p = handle(p)?;
        let q = read_q(q, q_len)?;
        let qd = read_q(qd, qd_len)?;
        p.plant.set_state(q, qd, finite(time)?)?;
        Ok(())
    })
}

pub(crate) fn plant_ee<T: Prec>(
    p: *mut EapfPlant<T>,
    position: *mut T,
    position_len: usize,
    velocity: *mut T,
    velocity_len: usize,
) -> eapf_status_t {
    guard(|| {
        let p = handle(p)?;
        let po = Out::<T, 3>::new(position, position_len)?;
        let vo = out_opt::<T, 3>(velocity, velocity_len)?;
        let (x, v) = p.plant.ee_position_velocity()?;
        let (x, v) = (po.ready(x.into())?, ready_opt(vo, v.into())?);
        x.write();
        write_opt(v);
        Ok(())
    })
}

// ===================================================================== exports (double)
// Every `#[no_mangle]` function below has a `float` twin in `src/float/plant.rs`,
// generated by `ffi/gen`.

/// The default plant configuration (1 ms RK4 steps, no payload, no friction).
#[no_mangle]
pub unsafe extern "C" fn eapf_plant_config_default(
    config: *mut eapf_plant_config_t,
) -> eapf_status_t {
    plant_config_default(config)
}

/// Storage a plant handle needs: `*size` bytes aligned to `*align`.
#[no_mangle]
pub unsafe extern "C" fn eapf_plant_storage(size: *mut usize, align: *mut usize) -> eapf_status_t {
    guard(|| storage_of::<eapf_plant_t>(size, align))
}

/// A simulated arm in caller storage: a copy of `model` (plus the payload of
/// `config`; NULL `config` = defaults) at `q0` (rad), `qd0` (rad/s), t = 0.
#[no_mangle]
pub unsafe extern "C" fn eapf_plant_init(
    storage: *mut c_void,
    storage_size: usize,
    model: *const eapf_model_t,
    q0: *const f64,
    q0_len: usize,
    qd0: *const f64,
    qd0_len: usize,
    config: *const eapf_plant_config_t,
    plant: *mut *mut eapf_plant_t,
) -> eapf_status_t {
    guard(|| {
        init_in(storage, storage_size, plant, || {
            make_plant(model, q0, q0_len, qd0, qd0_len, config)
        })
    })
}

/// Ends a handle made by `eapf_plant_init`.
#[no_mangle]
pub unsafe extern "C" fn eapf_plant_deinit(plant: *mut eapf_plant_t) -> eapf_status_t {
    guard(|| deinit(plant))
}

/// Heap version of `eapf_plant_init` (std builds only).
#[cfg(feature = "std")]
#[no_mangle]
pub unsafe extern "C" fn eapf_plant_new(
    model: *const eapf_model_t,
    q0: *const f64,
    q0_len: usize,
    qd0: *const f64,
    qd0_len: usize,
    config: *const eapf_plant_config_t,
    plant: *mut *mut eapf_plant_t,
) -> eapf_status_t {
    guard(|| {
        new_boxed(plant, || {
            make_plant(model, q0, q0_len, qd0, qd0_len, config)
        })
    })
}

/// Frees a handle made by `eapf_plant_new` (std builds only).
#[cfg(feature = "std")]
#[no_mangle]
pub unsafe extern "C" fn eapf_plant_free(plant: *mut eapf_plant_t) -> eapf_status_t {
    guard(|| free_boxed(plant))
}

/// Advances the plant by `dt` s (0 < dt ≤ `EAPF_MAX_PLANT_DT`, at most 1e5
/// substeps) under constant torques `tau` (N·m, 7), in ceil(dt / max_step)
/// RK4 substeps. On error the state is unchanged.
#[no_mangle]
pub unsafe extern "C" fn eapf_plant_step(
    plant: *mut eapf_plant_t,
    tau: *const f64,
    tau_len: usize,
    dt: f64,
) -> eapf_status_t {
    plant_step(plant, tau, tau_len, dt)
}

/// The plant state: `q` (rad, 7), `qd` (rad/s, 7), `time` (s); each optional.
#[no_mangle]
pub unsafe extern "C" fn eapf_plant_get_state(
    plant: *const eapf_plant_t,
    q: *mut f64,
    q_len: usize,
    qd: *mut f64,
    qd_len: usize,
    time: *mut f64,
) -> eapf_status_t {
    plant_get_state(plant, q, q_len, qd, qd_len, time)
}

/// Sets the plant state (rad, rad/s, 7 each) and time (s).
#[no_mangle]
pub unsafe extern "C" fn eapf_plant_set_state(
    plant: *mut eapf_plant_t,
    q: *const f64,
    q_len: usize,
    qd: *const f64,
    qd_len: usize,
    time: f64,
) -> eapf_status_t {
    plant_set_state(plant, q, q_len, qd, qd_len, time)
}

/// End-effector position (m, 3) and linear velocity (m/s, 3, optional),
/// base frame.
#[no_mangle]
pub unsafe extern "C" fn eapf_plant_ee(
    plant: *mut eapf_plant_t,
    position: *mut f64,
    position_len: usize,
    velocity: *mut f64,
    velocity_len: usize,
) -> eapf_status_t {
    plant_ee(plant, position, position_len, velocity, velocity_len)
}
