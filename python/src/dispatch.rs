//! The core is generic over the number of joints `N` (a const generic); Python
//! picks it at run time. `AnyModel` holds a model of 1 to [`MAX_DOF`] joints
//! and the macros below run one generic body for whichever `N` it holds.

use eapf_core::ArmModel;

/// Most joints a model may have from Python (the core itself has no limit;
/// each supported count is compiled once).
pub const MAX_DOF: usize = 9;

/// A model of any supported number of joints. (Variants differ in size; a
/// Python `Model` holds one for its lifetime, so boxing would only add an
/// indirection to every call.)
#[derive(Debug, Clone)]
#[allow(clippy::large_enum_variant)]
pub enum AnyModel {
    /// 1 joint.
    D1(ArmModel<f64, 1>),
    /// 2 joints.
    D2(ArmModel<f64, 2>),
    /// 3 joints.
    D3(ArmModel<f64, 3>),
    /// 4 joints.
    D4(ArmModel<f64, 4>),
    /// 5 joints.
    D5(ArmModel<f64, 5>),
    /// 6 joints.
    D6(ArmModel<f64, 6>),
    /// 7 joints (the Gen3).
    D7(ArmModel<f64, 7>),
    /// 8 joints.
    D8(ArmModel<f64, 8>),
    /// 9 joints.
    D9(ArmModel<f64, 9>),
}

macro_rules! from_model {
    ($($v:ident $n:literal),*) => {$(
        impl From<ArmModel<f64, $n>> for AnyModel {
            fn from(m: ArmModel<f64, $n>) -> Self {
                AnyModel::$v(m)
            }
        }
    )*};
}
from_model!(D1 1, D2 2, D3 3, D4 4, D5 5, D6 6, D7 7, D8 8, D9 9);

/// The model inside an [`AnyModel`] when it has `N` joints.
pub trait Pick<const N: usize> {
    /// `None` when the joint count differs.
    fn pick(&self) -> Option<&ArmModel<f64, N>>;
}

macro_rules! pick {
    ($($v:ident $n:literal),*) => {$(
        impl Pick<$n> for AnyModel {
            fn pick(&self) -> Option<&ArmModel<f64, $n>> {
                match self {
                    AnyModel::$v(m) => Some(m),
                    _ => None,
                }
            }
        }
    )*};
}
pick!(D1 1, D2 2, D3 3, D4 4, D5 5, D6 6, D7 7, D8 8, D9 9);

/// Defines `enum $name { D1($ty<1>), …, D9($ty<9>) }` with `From` impls.
#[macro_export]
macro_rules! any_dof {
    ($(#[$meta:meta])* $name:ident, $ty:ident) => {
        $(#[$meta])*
        #[allow(clippy::large_enum_variant)]
        pub enum $name {
            /// 1 joint.
            D1($ty<1>),
            /// 2 joints.
            D2($ty<2>),
            /// 3 joints.
            D3($ty<3>),
            /// 4 joints.
            D4($ty<4>),
            /// 5 joints.
            D5($ty<5>),
            /// 6 joints.
            D6($ty<6>),
            /// 7 joints.
            D7($ty<7>),
            /// 8 joints.
            D8($ty<8>),
            /// 9 joints.
            D9($ty<9>),
        }
        $crate::any_dof!(@from $name, $ty, D1 1, D2 2, D3 3, D4 4, D5 5, D6 6, D7 7, D8 8, D9 9);
    };
    (@from $name:ident, $ty:ident, $($v:ident $n:literal),*) => {$(
        impl From<$ty<$n>> for $name {
            fn from(x: $ty<$n>) -> Self {
                $name::$v(x)
            }
        }
    )*};
}

impl AnyModel {
    /// Number of joints.
    pub fn dof(&self) -> usize {
        crate::dispatch!(self, _m, N => N)
    }
}

/// Runs `$body` with `$m` bound to the `ArmModel<f64, N>` inside `$value` (an
/// `&AnyModel`) and the const `$N` set to its joint count. With a leading
/// enum path, the same for any enum made by [`any_dof!`].
#[macro_export]
macro_rules! dispatch {
    ($value:expr, $m:ident, $N:ident => $body:expr) => {
        $crate::dispatch!($crate::dispatch::AnyModel; $value, $m, $N => $body)
    };
    ($E:path; $value:expr, $m:ident, $N:ident => $body:expr) => {{
        use $E as __A;
        match $value {
            __A::D1($m) => {
                #[allow(dead_code)]
                const $N: usize = 1;
                $body
            }
            __A::D2($m) => {
                #[allow(dead_code)]
                const $N: usize = 2;
                $body
            }
            __A::D3($m) => {
                #[allow(dead_code)]
                const $N: usize = 3;
                $body
            }
            __A::D4($m) => {
                #[allow(dead_code)]
                const $N: usize = 4;
                $body
            }
            __A::D5($m) => {
                #[allow(dead_code)]
                const $N: usize = 5;
                $body
            }
            __A::D6($m) => {
                #[allow(dead_code)]
                const $N: usize = 6;
                $body
            }
            __A::D7($m) => {
                #[allow(dead_code)]
                const $N: usize = 7;
                $body
            }
            __A::D8($m) => {
                #[allow(dead_code)]
                const $N: usize = 8;
                $body
            }
            __A::D9($m) => {
                #[allow(dead_code)]
                const $N: usize = 9;
                $body
            }
        }
    }};
}

/// Runs `$body` with the const `$N` equal to the run-time joint count `$n`;
/// `$otherwise` when `$n` is not supported.
#[macro_export]
macro_rules! with_dof {
    ($n:expr, $N:ident => $body:expr, $otherwise:expr) => {{
        match $n {
            1 => {
                const $N: usize = 1;
                $body
            }
            2 => {
                const $N: usize = 2;
                $body
            }
            3 => {
                const $N: usize = 3;
                $body
            }
            4 => {
                const $N: usize = 4;
                $body
            }
            5 => {
                const $N: usize = 5;
                $body
            }
            6 => {
                const $N: usize = 6;
                $body
            }
            7 => {
                const $N: usize = 7;
                $body
            }
            8 => {
                const $N: usize = 8;
                $body
            }
            9 => {
                const $N: usize = 9;
                $body
            }
            _ => $otherwise,
        }
    }};
}
