/* Firmware image that measures one control tick in float on the emulated
   Cortex-M4F: each measured call sits between eapf_mark_begin/eapf_mark_end
   (scripts/firmware.py counts the instructions between them in QEMU's
   one-instruction-per-block trace) on a stack painted 16 KiB deep below the
   caller (high-water mark in bytes). Prints
   `MEASURE <id> <entry> f32 <stack bytes>` per call, ids in call order. The
   `empty` row is the harness overhead. */
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "eapf_f32.h"

#define PAINT_BYTES (16u * 1024u)
#define PAINT 0xA5C3E1F0u

/* Different bodies, so the linker cannot fold them into one address. */
__attribute__((noinline)) void eapf_mark_begin(int id) { __asm__ volatile("" ::"r"(id) : "memory"); }
__attribute__((noinline)) void eapf_mark_end(int id) { __asm__ volatile("nop" ::"r"(id) : "memory"); }

static uint32_t *paint_low;

__attribute__((noinline)) static void paint(uintptr_t sp) {
    uint32_t *p = (uint32_t *)(sp - PAINT_BYTES);
    uint32_t *top = (uint32_t *)(sp - 256u); /* leave this helper's own frame alone */
    paint_low = p;
    while (p < top) {
        *p++ = PAINT;
    }
}

static unsigned used_below(uintptr_t sp) {
    uint32_t *p = paint_low;
    while (*p == PAINT) {
        ++p;
    }
    return (unsigned)(sp - (uintptr_t)p);
}

static uintptr_t sp_now(void) {
    uintptr_t sp;
    __asm__ volatile("mov %0, sp" : "=r"(sp));
    return sp;
}

static int next_id;

#define MEASURE(name, call)                                                   \
    do {                                                                      \
        uintptr_t sp_ = sp_now();                                             \
        eapf_status_t st_;                                                    \
        int id_ = next_id++;                                                  \
        paint(sp_);                                                           \
        eapf_mark_begin(id_);                                                 \
        st_ = (call);                                                         \
        eapf_mark_end(id_);                                                   \
        if (st_ != EAPF_OK) {                                                 \
            printf("error %d in %s\n", (int)st_, name);                       \
            return 1;                                                         \
        }                                                                     \
        printf("MEASURE %d %s f32 %u\n", id_, name, used_below(sp_));         \
    } while (0)

static union {
    unsigned char bytes[16 * 1024];
    unsigned long long align_;
} arena;
static size_t used;

static void *take(size_t size, size_t align) {
    size_t start = (used + align - 1) / align * align;
    if (start + size > sizeof arena.bytes) {
        return NULL;
    }
    used = start + size;
    return arena.bytes + start;
}

static eapf_status_t nothing(void) { return EAPF_OK; }

int main(void) {
    eapf_model_f32_t *model;
    eapf_scene_f32_t *scene;
    eapf_planner_f32_t *planner;
    eapf_controller_f32_t *controller;
    eapf_plant_f32_t *plant;
    eapf_planner_config_f32_t config;
    eapf_planner_output_f32_t ref;
    eapf_controller_output_f32_t ctc;
    float start[EAPF_DOF], goal[EAPF_DOF], kp[EAPF_DOF], kd[EAPF_DOF], q[EAPF_DOF],
        qd[EAPF_DOF];
    size_t size, align;
    void *mem;
    int tick;

#define SETUP(kind, call)                                                     \
    if (eapf_##kind##_storage_f32(&size, &align) != EAPF_OK ||                \
        (mem = take(size, align)) == NULL || (call) != EAPF_OK) {             \
        printf("setup of %s failed\n", #kind);                                \
        return 1;                                                             \
    }
    SETUP(model, eapf_model_init_gen3_f32(mem, size, &model));
    SETUP(scene, eapf_scene_init_paper_f32(mem, size, &scene));
    eapf_paper_start_f32(start, EAPF_DOF);
    eapf_paper_goal_f32(goal, EAPF_DOF);
    eapf_planner_config_preset_f32(model, EAPF_PLANNER_PRESET_EAPF, &config);
    SETUP(planner, eapf_planner_init_f32(mem, size, model, &config, EAPF_GOAL_KIND_JOINT, goal,
                                         EAPF_DOF, start, EAPF_DOF, &planner));
    eapf_controller_gains_preset_f32(EAPF_GAINS_PRESET_PAPER_EAPF, kp, EAPF_DOF, kd, EAPF_DOF);
    SETUP(controller, eapf_controller_init_f32(mem, size, kp, EAPF_DOF, kd, EAPF_DOF, 1,
                                               &controller));
    memset(qd, 0, sizeof qd);
    SETUP(plant, eapf_plant_init_f32(mem, size, model, start, EAPF_DOF, qd, EAPF_DOF, NULL,
                                     &plant));

    MEASURE("empty", nothing());
    /* Three ticks from the start (the arm moves off towards the obstacles):
       planner step, controller step, plant step (simulation, not firmware work). */
    for (tick = 0; tick < 3; ++tick) {
        eapf_plant_get_state_f32(plant, q, EAPF_DOF, qd, EAPF_DOF, NULL);
        MEASURE("planner_step", eapf_planner_step_f32(planner, model, scene, &ref));
        MEASURE("controller_step",
                eapf_controller_step_f32(controller, model, q, EAPF_DOF, qd, EAPF_DOF, ref.q,
                                         EAPF_DOF, ref.qd, EAPF_DOF, ref.qdd, EAPF_DOF, &ctc));
        MEASURE("plant_step_10ms", eapf_plant_step_f32(plant, ctc.tau, EAPF_DOF, config.dt));
    }
    printf("ARENA %u\n", (unsigned)used);
    return 0;
}
