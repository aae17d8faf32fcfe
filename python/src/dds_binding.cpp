// ltl2cbf.dds from Python: the DDS controller (`ltl2cbf run`) hosted in the
// user's own Python process — a dds::Node and a dds::Controller over a plan
// the module compiled or loaded. run() steps on its own thread while the
// calling thread keeps Python's signals (Ctrl-C stops the run and raises
// KeyboardInterrupt); step() lets a script drive the loop itself.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "ltl2cbf/dds/controller.hpp"
#include "plan_handle.hpp"

namespace py = pybind11;

namespace ltl2cbf::python {
namespace {

dds::QosProfile qos_named(const std::string& name, const char* what) {
  if (name == "sensor_data") return dds::sensor_data_qos();
  if (name == "default") return dds::default_qos();
  throw py::value_error(std::string(what) + ": expected 'sensor_data' or 'default', not '" + name + "'");
}

double seconds(double value, const char* what) {
  if (!std::isfinite(value) || value < 0)
    throw py::value_error(std::string(what) + ": expected a finite number ≥ 0, not " + std::to_string(value));
  return value;
}

class RosController {
 public:
  RosController(PlanPtr plan, std::optional<int> domain, bool loopback, bool use_sim_time,
                const std::string& pose_topic, const std::string& cmd_topic, const std::string& state_topic,
                bool odometry, bool twist_stamped, const std::string& pose_qos, const std::string& cmd_qos,
                double stale_after, double stop_within, double pose_error, bool resume, double sim_wait,
                bool step_on_poses)
      : plan_(require_plan(plan, "Controller")) {
    dds::NodeOptions n;
    if (domain) {
      n.domain = *domain;
    } else {
      const char* env = std::getenv("ROS_DOMAIN_ID");
      n.domain = env && *env ? std::atoi(env) : 0;
    }
    if (n.domain < 0 || n.domain > 232)
      throw py::value_error("domain: expected a DDS domain id in 0–232, not " + std::to_string(n.domain));
    n.sim_time = use_sim_time;
    if (loopback) n.config = dds::loopback_config();
    dds::ControllerOptions o;
    o.pose_topic = pose_topic;
    o.command_topic = cmd_topic;
    o.state_topic = state_topic;
    o.pose_type = odometry ? dds::PoseType::kOdometry : dds::PoseType::kPoseStamped;
    o.command_type = twist_stamped ? dds::CommandType::kTwistStamped : dds::CommandType::kTwist;
    o.pose_qos = qos_named(pose_qos, "pose_qos");
    o.command_qos = qos_named(cmd_qos, "cmd_qos");
    o.stale_after = seconds(stale_after, "stale_after");
    o.stop_within = seconds(stop_within, "stop_within");
    o.pose_error = seconds(pose_error, "pose_error");
    o.sim_wait = seconds(sim_wait, "sim_wait");
    o.resume = resume;
    o.step_on_poses = step_on_poses;
    if (plan_->c.input == driver::Compilation::Input::Mission) o.source = plan_->c.source.get();
    node_ = std::make_unique<dds::Node>(n);
    if (!node_->ok()) throw py::value_error(node_->error());
    controller_ = std::make_unique<dds::Controller>(plan_->mission(), *plan_->c.plan, *node_, o);
    if (!controller_->ok()) throw py::value_error(controller_->error());
  }

  /// Steps until `duration` s of node time (0: until interrupted). The
  /// controller runs on a thread of its own; this one wakes every 50 ms to
  /// let Python handle signals.
  py::dict run(double duration) {
    seconds(duration, "duration");
    std::atomic<bool> stop{false};
    std::atomic<bool> done{false};
    bool interrupted = false;
    {
      py::gil_scoped_release unlocked;
      std::thread worker([&] {
        controller_->run(stop, duration);
        done = true;
      });
      while (!done) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        py::gil_scoped_acquire locked;
        if (PyErr_CheckSignals() != 0) {
          interrupted = true;
          stop = true;
          break;
        }
      }
      worker.join();
    }
    if (interrupted) throw py::error_already_set();
    return stats();
  }

  void step() {
    py::gil_scoped_release unlocked;
    controller_->step();
  }

  py::object state() const { return py::module_::import("json").attr("loads")(controller_->state_json()); }

  py::dict stats() const {
    const auto& s = controller_->stats();
    py::dict d;
    d["steps"] = s.steps;
    d["missed_deadlines"] = s.missed_deadlines;
    d["stale_steps"] = s.stale_steps;
    d["waiting_steps"] = s.waiting_steps;
    d["cpu_p50"] = dds::percentile(s.step_cpu, 0.5);
    d["cpu_p99"] = dds::percentile(s.step_cpu, 0.99);
    d["cpu_max"] = dds::percentile(s.step_cpu, 1.0);
    d["jitter_p99"] = dds::percentile(s.jitter, 0.99);
    return d;
  }

  const dds::Controller& controller() const { return *controller_; }

 private:
  PlanPtr plan_;
  std::unique_ptr<dds::Node> node_;
  std::unique_ptr<dds::Controller> controller_;
};

}  // namespace

void bind_dds(py::module_& m) {
  py::class_<RosController>(m, "RosController")
      .def(py::init<PlanPtr, std::optional<int>, bool, bool, const std::string&, const std::string&, const std::string&,
                    bool, bool, const std::string&, const std::string&, double, double, double, bool, double, bool>(),
           py::arg("plan"), py::arg("domain"), py::arg("loopback"), py::arg("use_sim_time"), py::arg("pose_topic"),
           py::arg("cmd_topic"), py::arg("state_topic"), py::arg("odometry"), py::arg("twist_stamped"),
           py::arg("pose_qos"), py::arg("cmd_qos"), py::arg("stale_after"), py::arg("stop_within"),
           py::arg("pose_error"), py::arg("resume"), py::arg("sim_wait"), py::arg("step_on_poses"))
      .def("run", &RosController::run, py::arg("duration"))
      .def("step", &RosController::step)
      .def_property_readonly("state", &RosController::state)
      .def_property_readonly("stats", &RosController::stats)
      .def("summary", [](const RosController& c) { return c.controller().summary(); })
      .def_property_readonly("problem", [](const RosController& c) { return c.controller().problem(); })
      .def_property_readonly("cycles", [](const RosController& c) { return c.controller().cycles(); })
      .def_property_readonly("resumed_at", [](const RosController& c) { return c.controller().resumed_at(); });
}

}  // namespace ltl2cbf::python
