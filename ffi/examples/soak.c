/*
 * The soak of the closed loop through the C ABI (C99): `ticks` 1 ms control
 * ticks of E-APF planning + computed torque (the paper's E-APF gains K_p 49,
 * K_d 11.2, torques saturated at the Gen3's limits) against the RK4 plant,
 * with the paper's three obstacles moving back and forth (sinusoids of 5 cm,
 * periods 7, 11 and 13 s) and the goal alternating between the paper's goal
 * and start: the next goal once the arm has been within 0.01 rad of the goal
 * and slower than 0.01 rad/s for 1 s, or after 120 s. Two modes:
 *
 *   plan      plan-then-track: at each goal switch the whole path is planned
 *             (eapf_planner_plan_path, from the measured state, against the
 *             obstacles of that instant) and its waypoints become a quintic
 *             B-spline (eapf_trajectory_init) tracked by computed torque;
 *   reactive  a streaming planner (1 ms steps) gives the reference each tick,
 *             restarted from the measured state when they differ by more than
 *             0.05 rad; one planner per goal (deinit / init in one storage).
 *
 * Every tick checks that every call returns EAPF_OK and every value is
 * finite, and measures the energy balance of the plant, E(t+h) − E(t) =
 * τ·(q(t+h) − q(t)) (exact for a torque held over the tick and no friction:
 * the residual is the integrator's error), the joint limits and the resident
 * memory (every 10,000 ticks). Prints `soak <name> <values...>` records and
 * the final state as hexadecimal bit patterns (scripts/soak.py compares two
 * runs and checks the figures).
 *
 *   cc -std=c99 -O2 -Iffi/include ffi/examples/soak.c target/release/libeapf.a -lm -lpthread -ldl
 *   ./a.out 1000000 reactive        (-DEAPF_SOAK_F32: the float API)
 *
 * Handles live in static storage (eapf_xxx_init): nothing is allocated per tick.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#ifdef EAPF_SOAK_F32
#include "eapf_f32.h"
typedef float real;
#define FN(name) name##_f32
#define TY(name) eapf_##name##_f32_t
#define PREC "f32"
#else
#include "eapf.h"
typedef double real;
#define FN(name) name
#define TY(name) eapf_##name##_t
#define PREC "f64"
#endif

#define TICK 0.001          /* control period, s */
#define SEGMENT_MAX 120000  /* most ticks per goal (120 s) */
#define SETTLED 1000        /* ticks at the goal before the next one (1 s) */
#define RESYNC 0.05         /* reactive: restart the planner beyond this error, rad */
#define RSS_EVERY 10000     /* ticks between resident-memory samples */
#define SOAK_MAX_WAYPOINTS 2048 /* waypoint rows a whole-path plan may return */
#define ARRIVED 0.01        /* at the goal: within this, rad, and slower than this, rad/s */

#define CHECK(call)                                                               \
    do {                                                                          \
        eapf_status_t st_ = (call);                                               \
        if (st_ != EAPF_OK) {                                                     \
            printf("soak error tick %ld status %d (%s) line %d: %s\n", tick,      \
                   (int)st_, eapf_status_str(st_), __LINE__, #call);              \
            return 1;                                                             \
        }                                                                         \
    } while (0)

/* Storage for every handle: aligned for any of them. */
typedef union {
    unsigned char bytes[32 * 1024];
    long double align_;
} storage_t;
static storage_t s_model, s_scene, s_planner, s_controller, s_plant, s_trajectory;

static long tick;

static int finite_all(const real *x, int n) {
    int i;
    for (i = 0; i < n; ++i) {
        if (!isfinite((double)x[i])) {
            return 0;
        }
    }
    return 1;
}

static double max_abs_diff(const real *a, const real *b) {
    double m = 0;
    int i;
    for (i = 0; i < EAPF_DOF; ++i) {
        double d = fabs((double)a[i] - (double)b[i]);
        if (d > m) {
            m = d;
        }
    }
    return m;
}

static long rss_kib(void) {
    long pages = 0, resident = 0;
    FILE *f = fopen("/proc/self/statm", "r");
    if (f == NULL) {
        return -1;
    }
    if (fscanf(f, "%ld %ld", &pages, &resident) != 2) {
        resident = -1;
    }
    fclose(f);
    return resident < 0 ? -1 : resident * 4; /* 4 KiB pages (Linux x86-64, arm64) */
}

static void print_hex(const char *name, const real *x, int n) {
    int i;
    printf("soak %s", name);
    for (i = 0; i < n; ++i) {
        unsigned char b[sizeof(real)];
        size_t k;
        memcpy(b, &x[i], sizeof(real));
        printf(" ");
        for (k = sizeof(real); k-- > 0;) {
            printf("%02x", b[k]);
        }
    }
    printf("\n");
}

/* The moving obstacles: base pose of the paper's three, a direction and a period each. */
static const double AMPLITUDE = 0.05;
static const double PERIOD[3] = {7.0, 11.0, 13.0};
static const double DIRECTION[3][3] = {{1, 0, 0}, {0, 0.6, 0.8}, {0.8, 0.6, 0}};

int main(int argc, char **argv) {
    long ticks = argc > 1 ? atol(argv[1]) : 1000000;
    int reactive = argc > 2 && strcmp(argv[2], "reactive") == 0;
    TY(model) * model;
    TY(scene) * scene;
    TY(planner) *planner = NULL;
    TY(controller) * controller;
    TY(plant) * plant;
    TY(trajectory) *trajectory = NULL;
    TY(planner_config) config;
    TY(arm_params) params;
    TY(obstacle) base[3], moved;
    TY(controller_output) ctc;
    TY(planner_output) out;
    TY(trajectory_sample) sample;
    TY(plan_result) result;
    TY(clearance) cl;
    static real waypoints[8 * SOAK_MAX_WAYPOINTS];
    static real points[7 * EAPF_MAX_CONTROL_POINTS];
    real goals[2][EAPF_DOF], kp[EAPF_DOF], kd[EAPF_DOF], zero[EAPF_DOF] = {0};
    real q[EAPF_DOF], qd[EAPF_DOF], q1[EAPF_DOF], qd1[EAPF_DOF], pstate[EAPF_DOF];
    real ref_q[EAPF_DOF], ref_qd[EAPF_DOF], ref_qdd[EAPF_DOF], *goal = goals[0];
    double max_residual = 0, drift = 0, work_abs = 0, max_energy = 0, min_clearance = INFINITY;
    double max_q_excess = 0, max_speed_ratio = 0, max_torque_ratio = 0, max_tracking = 0;
    long rss_warm = -1, rss_max = 0, rss_last = 0, resyncs = 0, replans = 0;
    long segment_start = 0, settled = 0;
    int segments = 0, reached = 0, i, k;
    clock_t c0 = clock();

    CHECK(FN(eapf_model_init_gen3)(&s_model, sizeof s_model, &model));
    CHECK(FN(eapf_model_params)(model, &params));
    CHECK(FN(eapf_scene_init_paper)(&s_scene, sizeof s_scene, &scene));
    for (k = 0; k < 3; ++k) {
        CHECK(FN(eapf_scene_get_obstacle)(scene, (size_t)k, &base[k]));
    }
    CHECK(FN(eapf_paper_goal)(goals[0], EAPF_DOF));
    CHECK(FN(eapf_paper_start)(goals[1], EAPF_DOF));
    CHECK(FN(eapf_controller_gains_preset)(EAPF_GAINS_PRESET_PAPER_EAPF, kp, EAPF_DOF, kd,
                                           EAPF_DOF));
    CHECK(FN(eapf_controller_init)(&s_controller, sizeof s_controller, kp, EAPF_DOF, kd,
                                   EAPF_DOF, 1, &controller));
    CHECK(FN(eapf_plant_init)(&s_plant, sizeof s_plant, model, goals[1], EAPF_DOF, zero,
                              EAPF_DOF, NULL, &plant));
    CHECK(FN(eapf_planner_config_preset)(model, EAPF_PLANNER_PRESET_EAPF, &config));
    if (reactive) {
        config.dt = (real)TICK; /* one planner step per control tick, in real time */
    }

    for (tick = 0; tick < ticks; ++tick) {
        double t = (double)tick * TICK;
        double e0, e1, ke, pe, work = 0, r;
        real kin, pot;
        /* Move the obstacles (position and velocity of this instant). */
        for (k = 0; k < 3; ++k) {
            double w = 2 * 3.14159265358979323846 / PERIOD[k];
            moved = base[k];
            for (i = 0; i < 3; ++i) {
                moved.centre[i] += (real)(AMPLITUDE * sin(w * t) * DIRECTION[k][i]);
                /* Plan mode plans whole paths against a snapshot: a whole-path plan
                   moves obstacles along their velocities (constant-velocity
                   prediction), which for these 7-13 s oscillations over a
                   multi-second plan would predict them up to 20 cm off. */
                moved.velocity[i] =
                    reactive ? (real)(AMPLITUDE * w * cos(w * t) * DIRECTION[k][i]) : (real)0;
                if (moved.shape == EAPF_SHAPE_CAPSULE) {
                    moved.axis[i] += (real)(AMPLITUDE * sin(w * t) * DIRECTION[k][i]);
                }
            }
            CHECK(FN(eapf_scene_set_obstacle)(scene, (size_t)k, &moved));
        }
        CHECK(FN(eapf_plant_get_state)(plant, q, EAPF_DOF, qd, EAPF_DOF, NULL));

        /* The next goal once settled at this one (or after SEGMENT_MAX ticks):
           replan (plan) or a new planner (reactive). */
        if (max_abs_diff(q, goal) < ARRIVED && max_abs_diff(qd, zero) < ARRIVED) {
            ++settled;
        } else {
            settled = 0;
        }
        if (tick == 0 || settled >= SETTLED || tick - segment_start >= SEGMENT_MAX) {
            if (settled >= SETTLED) {
                ++reached;
            }
            settled = 0;
            segment_start = tick;
            goal = goals[segments % 2 == 0 ? 0 : 1];
            ++segments;
            if (reactive) {
                if (planner != NULL) {
                    CHECK(FN(eapf_planner_deinit)(planner));
                }
                CHECK(FN(eapf_planner_init)(&s_planner, sizeof s_planner, model, &config,
                                            EAPF_GOAL_KIND_JOINT, goal, EAPF_DOF, q, EAPF_DOF,
                                            &planner));
                CHECK(FN(eapf_planner_sync)(planner, q, EAPF_DOF, qd, EAPF_DOF));
            } else {
                size_t n, rows, stride;
                real duration;
                CHECK(FN(eapf_planner_plan_path)(model, scene, &config, EAPF_GOAL_KIND_JOINT,
                                                 goal, EAPF_DOF, q, EAPF_DOF, (real)0.05,
                                                 waypoints, 8 * SOAK_MAX_WAYPOINTS, &result));
                rows = result.waypoint_count;
                /* Control points: start, the waypoints, the goal; at least 6 (a
                   quintic B-spline): the ends repeated (zero end derivatives). */
                n = 0;
                for (i = 0; i < 3; ++i) {
                    memcpy(&points[7 * n++], q, sizeof q);
                }
                /* Every stride-th waypoint and the last, so that the whole path
                   fits the control points however many waypoints it has. */
                stride = rows / (EAPF_MAX_CONTROL_POINTS - 7) + 1;
                for (k = 0; k < (int)rows; k += (int)stride) {
                    memcpy(&points[7 * n++], &waypoints[8 * k + 1], sizeof q);
                }
                if (rows > 0 && (rows - 1) % stride != 0) {
                    memcpy(&points[7 * n++], &waypoints[8 * (rows - 1) + 1], sizeof q);
                }
                /* A plan that did not reach ends where it stopped, never with a
                   jump to the goal (the next segment plans again from there). */
                for (i = 0; i < 3; ++i) {
                    memcpy(&points[7 * n++],
                           result.outcome == EAPF_PLAN_OUTCOME_REACHED || rows == 0
                               ? goal
                               : &waypoints[8 * (rows - 1) + 1],
                           sizeof q);
                }
                /* The planner's virtual time, with a margin for the smoothing. */
                duration = rows > 0 ? (real)(1.5 * (double)waypoints[8 * (rows - 1)] + 1.0)
                                    : (real)1.0;
                if (trajectory != NULL) {
                    CHECK(FN(eapf_trajectory_deinit)(trajectory));
                }
                CHECK(FN(eapf_trajectory_init)(&s_trajectory, sizeof s_trajectory, duration,
                                               points, 7 * n, &trajectory));
                ++replans;
            }
        }

        /* The reference. */
        if (reactive) {
            CHECK(FN(eapf_planner_get_state)(planner, pstate, EAPF_DOF, NULL, 0, NULL, NULL));
            if (max_abs_diff(pstate, q) > RESYNC) {
                CHECK(FN(eapf_planner_sync)(planner, q, EAPF_DOF, qd, EAPF_DOF));
                ++resyncs;
            }
            CHECK(FN(eapf_planner_step)(planner, model, scene, &out));
            memcpy(ref_q, out.q, sizeof ref_q);
            memcpy(ref_qd, out.qd, sizeof ref_qd);
            memcpy(ref_qdd, out.qdd, sizeof ref_qdd);
        } else {
            CHECK(FN(eapf_trajectory_evaluate)(trajectory, (real)((double)(tick - segment_start) *
                                                                      TICK),
                                               &sample));
            memcpy(ref_q, sample.q, sizeof ref_q);
            memcpy(ref_qd, sample.qd, sizeof ref_qd);
            memcpy(ref_qdd, sample.qdd, sizeof ref_qdd);
        }
        if (max_abs_diff(ref_q, q) > max_tracking) {
            max_tracking = max_abs_diff(ref_q, q);
        }

        /* Control, then the plant over one tick, and the energy balance. */
        CHECK(FN(eapf_controller_step)(controller, model, q, EAPF_DOF, qd, EAPF_DOF, ref_q,
                                       EAPF_DOF, ref_qd, EAPF_DOF, ref_qdd, EAPF_DOF, &ctc));
        CHECK(FN(eapf_model_kinetic_energy)(model, q, EAPF_DOF, qd, EAPF_DOF, &kin));
        CHECK(FN(eapf_model_potential_energy)(model, q, EAPF_DOF, &pot));
        e0 = (double)kin + (double)pot;
        CHECK(FN(eapf_plant_step)(plant, ctc.tau, EAPF_DOF, (real)TICK));
        CHECK(FN(eapf_plant_get_state)(plant, q1, EAPF_DOF, qd1, EAPF_DOF, NULL));
        if (!finite_all(q1, EAPF_DOF) || !finite_all(qd1, EAPF_DOF) ||
            !finite_all(ctc.tau, EAPF_DOF)) {
            printf("soak error tick %ld: non-finite state\n", tick);
            return 1;
        }
        CHECK(FN(eapf_model_kinetic_energy)(model, q1, EAPF_DOF, qd1, EAPF_DOF, &kin));
        CHECK(FN(eapf_model_potential_energy)(model, q1, EAPF_DOF, &pot));
        e1 = (double)kin + (double)pot;
        for (i = 0; i < EAPF_DOF; ++i) {
            work += (double)ctc.tau[i] * ((double)q1[i] - (double)q[i]);
        }
        r = e1 - e0 - work;
        drift += r;
        work_abs += fabs(work);
        if (fabs(r) > max_residual) {
            max_residual = fabs(r);
        }
        ke = (double)kin;
        pe = fabs((double)pot);
        if (ke + pe > max_energy) {
            max_energy = ke + pe;
        }

        /* Limits: positions, speeds, torques. */
        for (i = 0; i < EAPF_DOF; ++i) {
            double lo = (double)params.lower[i] - (double)q1[i];
            double hi = (double)q1[i] - (double)params.upper[i];
            double ex = lo > hi ? lo : hi;
            double sr = fabs((double)qd1[i]) / (double)params.velocity[i];
            double tr = fabs((double)ctc.tau[i]) / (double)params.effort[i];
            if (ex > max_q_excess) {
                max_q_excess = ex;
            }
            if (sr > max_speed_ratio) {
                max_speed_ratio = sr;
            }
            if (tr > max_torque_ratio) {
                max_torque_ratio = tr;
            }
        }
        if (tick % 100 == 0) {
            CHECK(FN(eapf_scene_clearance)(scene, model, q1, EAPF_DOF, &cl));
            if ((double)cl.clearance < min_clearance) {
                min_clearance = (double)cl.clearance;
            }
        }
        if (tick % RSS_EVERY == 0) {
            rss_last = rss_kib();
            if (tick >= ticks / 10 && rss_warm < 0) {
                rss_warm = rss_last;
            }
            if (rss_warm >= 0 && rss_last > rss_max) {
                rss_max = rss_last;
            }
        }
    }
    CHECK(FN(eapf_plant_get_state)(plant, q, EAPF_DOF, qd, EAPF_DOF, NULL));
    printf("soak run ticks %ld mode %s prec %s\n", ticks, reactive ? "reactive" : "plan", PREC);
    printf("soak energy max_residual_j %.6e drift_j %.6e work_abs_j %.6e max_energy_j %.6e\n",
           max_residual, drift, work_abs, max_energy);
    printf("soak limits q_excess_rad %.6e speed_ratio %.6e torque_ratio %.6e\n", max_q_excess,
           max_speed_ratio, max_torque_ratio);
    printf("soak motion goals %d reached %d tracking_max_rad %.6e min_clearance_m %.6e "
           "resyncs %ld replans %ld\n",
           segments, reached, max_tracking, min_clearance, resyncs, replans);
    printf("soak memory rss_warm_kib %ld rss_max_kib %ld rss_last_kib %ld\n", rss_warm, rss_max,
           rss_last);
    printf("soak time cpu_s %.3f\n", (double)(clock() - c0) / CLOCKS_PER_SEC);
    print_hex("final_q", q, EAPF_DOF);
    print_hex("final_qd", qd, EAPF_DOF);
    if (planner != NULL) {
        CHECK(FN(eapf_planner_deinit)(planner));
    }
    if (trajectory != NULL) {
        CHECK(FN(eapf_trajectory_deinit)(trajectory));
    }
    CHECK(FN(eapf_plant_deinit)(plant));
    CHECK(FN(eapf_controller_deinit)(controller));
    CHECK(FN(eapf_scene_deinit)(scene));
    CHECK(FN(eapf_model_deinit)(model));
    return 0;
}
