//! The planner variants compared side by side: classic APF and E-APF with each
//! added ingredient (goal-distance factor, local-minimum escape), the project's
//! default, the paper's printed gains and the paper's literal velocity sign.

use eapf_core::model::ArmModel;
use eapf_core::planner::PlannerConfig;

/// A named planner configuration.
#[derive(Debug, Clone, Copy)]
pub struct Variant {
    /// Short name used in tables.
    pub name: &'static str,
    /// What it is.
    pub description: &'static str,
    /// The configuration.
    pub config: PlannerConfig<f64, 7>,
}

/// The variants the reach suite (`plan_benchmark --suite reach`) runs by
/// default: the pure field without escape, the default with the random-walk
/// escape, classic APF with the goal factor and its escape (the random walk
/// unless switched), and the default (E-APF, goal factor, sampled escape).
pub const REACH_DEFAULT: [&str; 4] = [
    "eapf-only",
    "eapf+walk",
    "apf+goal+escape",
    "eapf (default)",
];

/// Every variant, the project's default (`eapf`) first among the E-APF ones.
pub fn all(model: &ArmModel<f64, 7>) -> Vec<Variant> {
    let apf = PlannerConfig::apf(model);
    let eapf = PlannerConfig::eapf(model);
    let with = |mut c: PlannerConfig<f64, 7>, factor: bool, escape: bool| {
        c.goal_factor.enabled = factor;
        c.escape.enabled = escape;
        c
    };
    let inertia = eapf.with_inertia_velocity_sign();
    vec![
        Variant {
            name: "apf",
            description: "classic APF (γ = 0), no goal factor, no escape",
            config: with(apf, false, false),
        },
        Variant {
            name: "apf+goal",
            description: "classic APF + Ge & Cui goal-distance factor",
            config: with(apf, true, false),
        },
        Variant {
            name: "apf+escape",
            description: "classic APF + random-walk escape",
            config: with(apf, false, true),
        },
        Variant {
            name: "apf+goal+escape",
            description: "classic APF + goal factor + random-walk escape",
            config: with(apf, true, true),
        },
        Variant {
            name: "eapf-only",
            description: "E-APF velocity terms (γ = 0.8) alone",
            config: with(eapf, false, false),
        },
        Variant {
            name: "eapf+goal",
            description: "E-APF + goal factor",
            config: with(eapf, true, false),
        },
        Variant {
            name: "eapf+escape",
            description: "E-APF + escape (sampled)",
            config: with(eapf, false, true),
        },
        Variant {
            name: "eapf (default)",
            description: "E-APF + goal factor + sampled escape: the project's default",
            config: eapf,
        },
        Variant {
            name: "eapf+walk",
            description: "default with the random-walk escape instead of the sampled one",
            config: {
                let mut c = eapf;
                c.escape.sampling.enabled = false;
                c
            },
        },
        Variant {
            name: "eapf-inertia-sign",
            description:
                "default, with the consistent (inertia-adding) velocity-term sign, m_v = 1",
            config: inertia,
        },
        Variant {
            name: "apf-paper-gains",
            description: "classic APF with the paper's printed k_r = 10",
            config: PlannerConfig::paper_apf(model),
        },
        Variant {
            name: "eapf-paper-gains",
            description: "default E-APF with the paper's printed k_r = 10",
            config: PlannerConfig::paper_eapf(model),
        },
    ]
}
