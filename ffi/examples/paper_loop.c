/*
 * The paper's scene through the C ABI (C99): plan it with the project's
 * default E-APF (whole path), then play it by streaming the planner one step
 * per control tick, tracked by the computed-torque controller (the paper's
 * E-APF gains K_p 49, K_d 11.2, torques saturated at the Gen3's limits)
 * against the simulated plant (RK4, 1 ms substeps). Prints the figures that
 * ffi/examples/paper_scene.rs prints from the Rust API.
 *
 * Build (host, double):
 *   cc -std=c99 -Wall -Wextra -Werror -pedantic -Iffi/include \
 *      ffi/examples/paper_loop.c target/release/libeapf.a -lm -lpthread -ldl
 * -DEAPF_LOOP_F32 uses the float entry points (as the firmware does);
 * -DEAPF_LOOP_NO_MAIN leaves out main() (the firmware calls eapf_paper_loop).
 *
 * Every handle lives in a static arena (eapf_xxx_init / eapf_xxx_deinit):
 * no allocator is needed, so the same code runs on the microcontroller.
 */
#include <stdio.h>
#include <string.h>
#include <math.h>

#ifdef EAPF_LOOP_F32
#include "eapf_f32.h"
#else
#include "eapf.h"
#endif

#ifdef EAPF_LOOP_F32
typedef float real;
#define FN(name) name##_f32
#define TY(name) eapf_##name##_f32_t
#define PREC "f32"
#else
typedef double real;
#define FN(name) name
#define TY(name) eapf_##name##_t
#define PREC "f64"
#endif

/* Control ticks to run at most (planner dt 10 ms: 20 s). */
#define MAX_TICKS 2000
/* Joint error to the goal at which the tracked arm counts as arrived, rad. */
#define ARRIVED_TOLERANCE 0.01

#define CHECK(call)                                                              \
    do {                                                                         \
        eapf_status_t st_ = (call);                                              \
        if (st_ != EAPF_OK) {                                                    \
            printf("error %d (%s) at line %d: %s\n", (int)st_,                   \
                   eapf_status_str(st_), __LINE__, #call);                  \
            return 1;                                                            \
        }                                                                        \
    } while (0)

/* A bump allocator over a static arena, honouring each handle's alignment. */
#ifndef EAPF_ARENA_BYTES
#define EAPF_ARENA_BYTES (64 * 1024)
#endif
static union {
    unsigned char bytes[EAPF_ARENA_BYTES];
    unsigned long long align_;
} arena;
static size_t arena_used;

static void *arena_take(size_t size, size_t align) {
    size_t start = (arena_used + align - 1) / align * align;
    if (start + size > sizeof arena.bytes) {
        return NULL;
    }
    arena_used = start + size;
    return arena.bytes + start;
}

#define STORAGE(kind, ptr, size)                                                 \
    do {                                                                         \
        size_t align_;                                                           \
        CHECK(FN(eapf_##kind##_storage)(&(size), &align_));                      \
        (ptr) = arena_take((size), align_);                                      \
        if ((ptr) == NULL) {                                                     \
            printf("arena too small for %s\n", #kind);                           \
            return 1;                                                            \
        }                                                                        \
    } while (0)

static real max_abs_diff(const real *a, const real *b) {
    real m = 0;
    int i;
    for (i = 0; i < EAPF_DOF; ++i) {
        real d = (real)fabs((double)(a[i] - b[i]));
        if (d > m) {
            m = d;
        }
    }
    return m;
}

/* Hooks for the firmware's measurements (no-ops elsewhere). */
#ifndef EAPF_TICK_BEGIN
#define EAPF_TICK_BEGIN(tick)
#define EAPF_TICK_END(tick)
#endif

int eapf_paper_loop(void) {
    TY(model) *model;
    TY(scene) *scene;
    TY(planner) *planner;
    TY(controller) *controller;
    TY(plant) *plant;
    void *mem;
    size_t size;
    TY(planner_config) config;
    TY(plan_result) result;
    TY(planner_output) ref;
    TY(controller_output) ctc;
    TY(clearance) cl;
    real start[EAPF_DOF], goal[EAPF_DOF], kp[EAPF_DOF], kd[EAPF_DOF];
    real q[EAPF_DOF], qd[EAPF_DOF], ee[3];
    real min_clearance, max_tracking, peak_torque, final_error;
    int tick, arrived = -1, planner_reached = -1, saturated_ticks = 0, i;

    STORAGE(model, mem, size);
    CHECK(FN(eapf_model_init_gen3)(mem, size, &model));
    STORAGE(scene, mem, size);
    CHECK(FN(eapf_scene_init_paper)(mem, size, &scene));
    CHECK(FN(eapf_paper_start)(start, EAPF_DOF));
    CHECK(FN(eapf_paper_goal)(goal, EAPF_DOF));
    CHECK(FN(eapf_planner_config_preset)(model, EAPF_PLANNER_PRESET_EAPF, &config));

#ifndef EAPF_LOOP_NO_PLAN
    /* 1. The whole path (waypoints not kept here: NULL, 0). Left out of the
       firmware (-DEAPF_LOOP_NO_PLAN): it streams only. */
    CHECK(FN(eapf_planner_plan_path)(model, scene, &config, EAPF_GOAL_KIND_JOINT, goal, EAPF_DOF, start,
                        EAPF_DOF, (real)0.05, NULL, 0, &result));
    printf("%s plan outcome %u steps %u escapes %u waypoints %u\n", PREC,
           (unsigned)result.outcome, (unsigned)result.steps, (unsigned)result.escapes,
           (unsigned)result.waypoint_count);
    printf("%s plan min_clearance %.9e peak_speed %.9e\n", PREC, (double)result.min_clearance,
           (double)result.peak_speed);
    printf("%s plan final_error %.9e\n", PREC, (double)max_abs_diff(result.q, goal));
#else
    (void)result;
#endif

    /* 2. Streaming: planner step -> computed torque -> plant, every dt. */
    STORAGE(planner, mem, size);
    CHECK(FN(eapf_planner_init)(mem, size, model, &config, EAPF_GOAL_KIND_JOINT, goal, EAPF_DOF,
                                start, EAPF_DOF, &planner));
    CHECK(FN(eapf_controller_gains_preset)(EAPF_GAINS_PRESET_PAPER_EAPF, kp, EAPF_DOF, kd, EAPF_DOF));
    STORAGE(controller, mem, size);
    CHECK(FN(eapf_controller_init)(mem, size, kp, EAPF_DOF, kd, EAPF_DOF, 1, &controller));
    memset(qd, 0, sizeof qd);
    STORAGE(plant, mem, size);
    CHECK(FN(eapf_plant_init)(mem, size, model, start, EAPF_DOF, qd, EAPF_DOF, NULL, &plant));

    min_clearance = (real)INFINITY;
    max_tracking = 0;
    peak_torque = 0;
    for (tick = 0; tick < MAX_TICKS; ++tick) {
        CHECK(FN(eapf_plant_get_state)(plant, q, EAPF_DOF, qd, EAPF_DOF, NULL));
        EAPF_TICK_BEGIN(tick);
        CHECK(FN(eapf_planner_step)(planner, model, scene, &ref));
        CHECK(FN(eapf_controller_step)(controller, model, q, EAPF_DOF, qd, EAPF_DOF, ref.q,
                                       EAPF_DOF, ref.qd, EAPF_DOF, ref.qdd, EAPF_DOF, &ctc));
        EAPF_TICK_END(tick);
        CHECK(FN(eapf_plant_step)(plant, ctc.tau, EAPF_DOF, config.dt));
        if (ctc.saturated != 0) {
            ++saturated_ticks;
        }
        for (i = 0; i < EAPF_DOF; ++i) {
            real t = (real)fabs((double)ctc.tau[i]);
            if (t > peak_torque) {
                peak_torque = t;
            }
        }
        CHECK(FN(eapf_plant_get_state)(plant, q, EAPF_DOF, qd, EAPF_DOF, NULL));
        CHECK(FN(eapf_scene_clearance)(scene, model, q, EAPF_DOF, &cl));
        if (cl.clearance < min_clearance) {
            min_clearance = cl.clearance;
        }
        if (max_abs_diff(q, ref.q) > max_tracking) {
            max_tracking = max_abs_diff(q, ref.q);
        }
        if (ref.status == EAPF_STEP_STATUS_REACHED && planner_reached < 0) {
            planner_reached = tick;
        }
        if (planner_reached >= 0 && max_abs_diff(q, goal) < (real)ARRIVED_TOLERANCE) {
            arrived = tick + 1;
            break;
        }
    }
    final_error = max_abs_diff(q, goal);
    CHECK(FN(eapf_plant_ee)(plant, ee, 3, NULL, 0));
    printf("%s stream ticks %d planner_reached %d arrived %d saturated_ticks %d\n", PREC, tick,
           planner_reached, arrived, saturated_ticks);
    printf("%s stream final_error %.9e max_tracking_error %.9e\n", PREC, (double)final_error,
           (double)max_tracking);
    printf("%s stream min_clearance %.9e peak_torque %.9e\n", PREC, (double)min_clearance,
           (double)peak_torque);
    printf("%s stream ee %.9e %.9e %.9e\n", PREC, (double)ee[0], (double)ee[1], (double)ee[2]);
    printf("%s stream q", PREC);
    for (i = 0; i < EAPF_DOF; ++i) {
        printf(" %.9e", (double)q[i]);
    }
    printf("\n");

    CHECK(FN(eapf_plant_deinit)(plant));
    CHECK(FN(eapf_controller_deinit)(controller));
    CHECK(FN(eapf_planner_deinit)(planner));
    CHECK(FN(eapf_scene_deinit)(scene));
    CHECK(FN(eapf_model_deinit)(model));
    printf("%s arena_bytes %lu\n", PREC, (unsigned long)arena_used);
    return arrived > 0 ? 0 : 2;
}

#ifndef EAPF_LOOP_NO_MAIN
int main(void) {
    return eapf_paper_loop();
}
#endif
