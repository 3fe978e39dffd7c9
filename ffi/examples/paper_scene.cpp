// The paper's scene through the C ABI from C++17: heap handles (eapf_xxx_new /
// eapf_xxx_free) owned by std::unique_ptr, errors as exceptions. Plans the
// whole path with the default E-APF, then streams the planner tick by tick
// through the computed-torque controller against the plant; prints the same
// records as paper_loop.c and the Rust twin paper_scene.rs (tests/test_ffi.py
// compares them).
//
//   c++ -std=c++17 -Wall -Wextra -Werror -Iffi/include ffi/examples/paper_scene.cpp
//       target/release/libeapf.a -lpthread -ldl -lm
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "eapf.h"

namespace {

void check(eapf_status_t s, const char *what) {
    if (s != EAPF_OK) {
        throw std::runtime_error(std::string(what) + ": " + eapf_status_str(s));
    }
}

template <typename T, eapf_status_t (*Free)(T *)>
struct Deleter {
    void operator()(T *p) const noexcept { (void)Free(p); }
};
template <typename T, eapf_status_t (*Free)(T *)>
using Owned = std::unique_ptr<T, Deleter<T, Free>>;

using Model = Owned<eapf_model_t, eapf_model_free>;
using Scene = Owned<eapf_scene_t, eapf_scene_free>;
using PlannerH = Owned<eapf_planner_t, eapf_planner_free>;
using Controller = Owned<eapf_controller_t, eapf_controller_free>;
using PlantH = Owned<eapf_plant_t, eapf_plant_free>;

using Joints = std::array<double, EAPF_DOF>;

double max_abs_diff(const double *a, const double *b) {
    double m = 0;
    for (int i = 0; i < EAPF_DOF; ++i) m = std::max(m, std::fabs(a[i] - b[i]));
    return m;
}

constexpr int kMaxTicks = 2000;          // as paper_loop.c
constexpr double kArrivedTolerance = 0.01;  // rad, as paper_loop.c

}  // namespace

int main() try {
    eapf_model_t *raw_model = nullptr;
    check(eapf_model_new_gen3(&raw_model), "model");
    Model model(raw_model);
    eapf_scene_t *raw_scene = nullptr;
    check(eapf_scene_new_paper(&raw_scene), "scene");
    Scene scene(raw_scene);
    Joints start{}, goal{}, kp{}, kd{};
    check(eapf_paper_start(start.data(), start.size()), "start");
    check(eapf_paper_goal(goal.data(), goal.size()), "goal");
    eapf_planner_config_t config{};
    check(eapf_planner_config_preset(model.get(), EAPF_PLANNER_PRESET_EAPF, &config), "preset");

    eapf_plan_result_t result{};
    check(eapf_planner_plan_path(model.get(), scene.get(), &config, EAPF_GOAL_KIND_JOINT, goal.data(), goal.size(),
                    start.data(), start.size(), 0.05, nullptr, 0, &result),
          "plan");
    std::printf("f64 plan outcome %u steps %u escapes %u waypoints %u\n",
                static_cast<unsigned>(result.outcome),
                result.steps, result.escapes, result.waypoint_count);
    std::printf("f64 plan min_clearance %.9e peak_speed %.9e\n", result.min_clearance,
                result.peak_speed);
    std::printf("f64 plan final_error %.9e\n", max_abs_diff(result.q, goal.data()));

    eapf_planner_t *raw_planner = nullptr;
    check(eapf_planner_new(model.get(), &config, EAPF_GOAL_KIND_JOINT, goal.data(), goal.size(),
                           start.data(), start.size(), &raw_planner),
          "planner");
    PlannerH planner(raw_planner);
    check(eapf_controller_gains_preset(EAPF_GAINS_PRESET_PAPER_EAPF, kp.data(), kp.size(), kd.data(), kd.size()),
          "gains");
    eapf_controller_t *raw_ctrl = nullptr;
    check(eapf_controller_new(kp.data(), kp.size(), kd.data(), kd.size(), 1, &raw_ctrl),
          "controller");
    Controller controller(raw_ctrl);
    Joints q{}, qd{};
    eapf_plant_t *raw_plant = nullptr;
    check(eapf_plant_new(model.get(), start.data(), start.size(), qd.data(), qd.size(), nullptr,
                         &raw_plant),
          "plant");
    PlantH plant(raw_plant);

    double min_clearance = std::numeric_limits<double>::infinity();
    double max_tracking = 0, peak_torque = 0;
    int tick = 0, arrived = -1, planner_reached = -1, saturated_ticks = 0;
    for (; tick < kMaxTicks; ++tick) {
        check(eapf_plant_get_state(plant.get(), q.data(), q.size(), qd.data(), qd.size(), nullptr),
              "state");
        eapf_planner_output_t ref{};
        check(eapf_planner_step(planner.get(), model.get(), scene.get(), &ref), "step");
        eapf_controller_output_t ctc{};
        check(eapf_controller_step(controller.get(), model.get(), q.data(), q.size(), qd.data(),
                                   qd.size(), ref.q, EAPF_DOF, ref.qd, EAPF_DOF, ref.qdd,
                                   EAPF_DOF, &ctc),
              "ctc");
        check(eapf_plant_step(plant.get(), ctc.tau, EAPF_DOF, config.dt), "plant step");
        if (ctc.saturated != 0) ++saturated_ticks;
        for (double t : ctc.tau) peak_torque = std::max(peak_torque, std::fabs(t));
        check(eapf_plant_get_state(plant.get(), q.data(), q.size(), qd.data(), qd.size(), nullptr),
              "state");
        eapf_clearance_t cl{};
        check(eapf_scene_clearance(scene.get(), model.get(), q.data(), q.size(), &cl), "clearance");
        min_clearance = std::min(min_clearance, cl.clearance);
        max_tracking = std::max(max_tracking, max_abs_diff(q.data(), ref.q));
        if (ref.status == EAPF_STEP_STATUS_REACHED && planner_reached < 0) planner_reached = tick;
        if (planner_reached >= 0 && max_abs_diff(q.data(), goal.data()) < kArrivedTolerance) {
            arrived = tick + 1;
            break;
        }
    }
    std::array<double, 3> ee{};
    check(eapf_plant_ee(plant.get(), ee.data(), ee.size(), nullptr, 0), "ee");
    std::printf("f64 stream ticks %d planner_reached %d arrived %d saturated_ticks %d\n", tick,
                planner_reached, arrived, saturated_ticks);
    std::printf("f64 stream final_error %.9e max_tracking_error %.9e\n",
                max_abs_diff(q.data(), goal.data()), max_tracking);
    std::printf("f64 stream min_clearance %.9e peak_torque %.9e\n", min_clearance, peak_torque);
    std::printf("f64 stream ee %.9e %.9e %.9e\n", ee[0], ee[1], ee[2]);
    std::printf("f64 stream q");
    for (double x : q) std::printf(" %.9e", x);
    std::printf("\n");
    return arrived > 0 ? 0 : 2;
} catch (const std::exception &e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
}
