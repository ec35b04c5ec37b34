// _viznav: the C++ half of the viznav Python module (viznav/__init__.py is the other).
// It binds the host's own experiment code, so that an env made from Python is vnhost's:
// the same plugins found the same way, params checked by the same code with the same
// one-line errors, the same reward (Eq. 12: the terms in the config's order, summed as
// Trainer::reward sums them), the same episode seeds and worlds. The GIL is released while
// an env resets or steps, so envs in different threads step at once.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <exception>
#include <functional>
#include <mutex>
#include <numeric>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>
#include <vn/error.hpp>

#include "experiment/config.hpp"
#include "experiment/experiment.hpp"
#include "outputs/checkpoint.hpp"
#include "train/trainer.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace vn::python {
namespace {

using host::Config;

// Plugin messages go to Python's logging, logger "viznav": a user sees the warnings by
// default and the rest with logging.basicConfig(level=logging.INFO).
class PythonLogger final : public Logger {
 public:
  void log(Level level, std::string_view message) override {
    if (!Py_IsInitialized()) return;
    py::gil_scoped_acquire gil;
    static const char* const method[] = {"debug", "info", "warning"};
    try {
      py::module_::import("logging").attr("getLogger")("viznav").attr(method[static_cast<int>(level)])(
          std::string(message));
    } catch (py::error_already_set&) {
      PyErr_Clear();  // a message lost is better than an exception out of a plugin's log call
    }
  }
};

// Plugins keep the logger they were given for their whole life, which may outlast any
// Python object: it is never destroyed.
Logger& python_log() {
  static auto* log = new PythonLogger;
  return *log;
}

// A config from YAML text (the Python layer writes it as JSON, which is YAML) or a file,
// with --set assignments applied in order.
Config config_from(const std::string& yaml_or_path, bool is_text, const std::string& name,
                   const std::vector<std::string>& sets) {
  Config config = is_text ? Config::parse(yaml_or_path, name) : host::load_config(yaml_or_path, {});
  for (const auto& assignment : sets) config.set(assignment);
  return config;
}

template <class T>
py::array_t<T> array_of(const T* data, std::vector<py::ssize_t> shape) {
  py::array_t<T> out(shape);
  std::memcpy(out.mutable_data(), data, static_cast<std::size_t>(out.size()) * sizeof(T));
  return out;
}

// An observation as numpy arrays: the features alone for an env without images, else a dict
// {features: float32 (n,), rgb: uint8 (H, W, 3), depth: float32 (H, W)}.
py::object to_python(const Observation& obs, const ObservationSpec& spec) {
  auto features = array_of(obs.features.data(), {obs.features.size()});
  if (!spec.rgb.present() && !spec.depth.present()) return std::move(features);
  py::dict out;
  out["features"] = features;
  if (spec.rgb.present()) out["rgb"] = array_of(obs.rgb.data.data(), {spec.rgb.height, spec.rgb.width, 3});
  if (spec.depth.present()) out["depth"] = array_of(obs.depth.data.data(), {spec.depth.height, spec.depth.width});
  return std::move(out);
}

// (3,), (64, 64, 3): as numpy writes a shape.
std::string shape_text(const std::vector<py::ssize_t>& shape) {
  std::string s = "(";
  for (std::size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
  return s + (shape.size() == 1 ? ",)" : ")");
}

// `value` as a C-contiguous array of T with exactly `shape`, or a vn::Error naming `what`.
// Numbers of another kind are converted (float64 features, int actions) unless `exact`.
template <class T>
py::array_t<T, py::array::c_style> checked_array(const py::handle& value, const std::string& what,
                                                 const std::vector<py::ssize_t>& shape, bool exact) {
  py::array a = py::array::ensure(value);
  if (!a) throw Error(what + " must be a numpy array or a list of numbers");
  const char kind = a.dtype().kind();
  const bool numeric = kind == 'f' || kind == 'i' || kind == 'u' || kind == 'b';
  if (!numeric || (exact && !a.dtype().is(py::dtype::of<T>()))) {
    throw Error(what + " must be " + (exact ? std::string(py::str(py::dtype::of<T>())) : "numbers") + ", not dtype " +
                std::string(py::str(a.dtype())));
  }
  const bool same =
      a.ndim() == static_cast<py::ssize_t>(shape.size()) && std::equal(shape.begin(), shape.end(), a.shape());
  if (!same)
    throw Error(what + " must have shape " + shape_text(shape) + ", not " +
                shape_text({a.shape(), a.shape() + a.ndim()}));
  return py::array_t<T, py::array::c_style | py::array::forcecast>::ensure(a);
}

// An observation from Python (for a policy): the dict or array to_python gives.
void from_python(const py::handle& value, const ObservationSpec& spec, Observation& obs) {
  const bool images = spec.rgb.present() || spec.depth.present();
  if (images && !py::isinstance<py::dict>(value)) {
    throw Error("the observation must be a dict with 'features'" + std::string(spec.rgb.present() ? ", 'rgb'" : "") +
                (spec.depth.present() ? ", 'depth'" : "") + " (what env.reset and env.step return)");
  }
  auto part = [&](const char* key) -> py::object {
    if (!images) return py::reinterpret_borrow<py::object>(value);
    py::dict d = py::reinterpret_borrow<py::dict>(value);
    if (!d.contains(key)) throw Error(std::string("the observation has no '") + key + "'");
    return d[key];
  };
  auto f =
      checked_array<float>(part("features"), images ? "obs['features']" : "the observation", {spec.features()}, false);
  std::memcpy(obs.features.data(), f.data(), sizeof(float) * static_cast<std::size_t>(spec.features()));
  if (spec.rgb.present()) {
    auto rgb = checked_array<std::uint8_t>(part("rgb"), "obs['rgb']", {spec.rgb.height, spec.rgb.width, 3}, true);
    std::memcpy(obs.rgb.data.data(), rgb.data(), obs.rgb.data.size());
  }
  if (spec.depth.present()) {
    auto depth = checked_array<float>(part("depth"), "obs['depth']", {spec.depth.height, spec.depth.width}, false);
    std::memcpy(obs.depth.data.data(), depth.data(), sizeof(float) * obs.depth.data.size());
  }
}

// An action from Python: shape (n,), numbers, finite; clipped to the bounds as vnhost's
// exploration clips its noisy actions.
void checked_action(const float* a, const ActionSpec& spec, Eigen::VectorXf& action) {
  for (int i = 0; i < spec.size(); ++i) {
    const float x = a[i];
    if (!std::isfinite(x)) {
      throw Error("the action's " + spec.names[static_cast<std::size_t>(i)] + " (entry " + std::to_string(i) + ") is " +
                  (std::isnan(x) ? "NaN" : "infinite") + ": an action must be finite");
    }
    action[i] = std::clamp(x, spec.low[i], spec.high[i]);
  }
}

void action_from_python(const py::handle& value, const ActionSpec& spec, Eigen::VectorXf& action) {
  checked_action(checked_array<float>(value, "the action", {spec.size()}, false).data(), spec, action);
}

// One env with its reward terms and step limit, stepped as vnhost's Trainer steps it.
class Session {
 public:
  explicit Session(host::EnvWithRewards built) : ex_(std::move(built)), action_(ex_.env->action_spec().size()) {
    for (EnvStep& s : steps_) ex_.env->prepare_step(s);
    terms_.resize(ex_.rewards.size());
  }

  static std::unique_ptr<Session> from(const std::string& yaml_or_path, bool is_text, const std::string& name,
                                       const std::vector<std::string>& sets) {
    return std::make_unique<Session>(
        host::build_env_with_rewards(
            host::read_spec(config_from(yaml_or_path, is_text, name, sets), host::Sections::env_and_rewards),
            python_log()));
  }

  // vnhost's episode `index` (0-based) of this config's run: its reset seed and world.
  std::pair<std::uint64_t, std::optional<std::uint64_t>> vnhost_episode(const std::string& mode,
                                                                        std::int64_t index) const {
    if (index < 0) throw Error("a vnhost episode's index counts from 0, not " + std::to_string(index));
    if (mode == "train") return {host::train_episode_seed(ex_.spec.run.seed, index), host::train_world(ex_.spec.run, index)};
    if (mode == "eval") return {host::eval_episode_seed(ex_.spec.run.seed, index), host::eval_world(ex_.spec.run, index)};
    throw Error("a vnhost episode is ('train', index) or ('eval', index), not ('" + shorten(mode) + "', ...)");
  }

  // The episode's start and its steps, without Python: what a VectorEnv's threads call.
  void start(std::uint64_t seed, std::optional<std::uint64_t> world) {
    env();  // not closed
    if (world && !ex_.env->select_world(*world)) {
      throw Error("env '" + ex_.spec.env.name() + "' has one world and cannot fly world " + std::to_string(*world) +
                  ": leave options['world'] out");
    }
    ex_.env->reset(seed, steps_[now_]);
    for (auto& w : ex_.rewards) w.term->reset();
    t_ = 0;
    started_ = true;
    ended_ = terminated_ = truncated_ = false;
    seed_ = seed;
    world_ = world;
  }

  void can_step() const {
    env();  // not closed
    if (!started_) throw Error("step() before reset(): call env.reset() first");
    if (ended_) throw Error("step() after the episode ended (terminated or truncated): call env.reset() first");
  }

  void advance(const Eigen::VectorXf& action) {
    const EnvStep& before = steps_[now_];
    EnvStep& now = steps_[1 - now_];
    ex_.env->step(action, now);
    reward_ = 0;
    for (std::size_t i = 0; i < ex_.rewards.size(); ++i) {
      const host::WeightedTerm& w = ex_.rewards[i];
      terms_[i] = w.term->compute(now.signals, before.signals);
      reward_ += w.weight * terms_[i];  // Eq. (12), in Trainer::reward's order
    }
    now_ = 1 - now_;
    ++t_;
    terminated_ = now.terminated;
    truncated_ = !terminated_ && ex_.spec.run.max_steps > 0 && t_ >= ex_.spec.run.max_steps;
    ended_ = terminated_ || truncated_;
  }

  py::tuple reset(std::uint64_t seed, std::optional<std::uint64_t> world) {
    {
      py::gil_scoped_release free;
      start(seed, world);
    }
    return py::make_tuple(obs(), reset_info());
  }

  py::tuple step(const py::handle& action) {
    can_step();
    action_from_python(action, ex_.env->action_spec(), action_);
    {
      py::gil_scoped_release free;
      advance(action_);
    }
    return py::make_tuple(obs(), reward_, terminated_, truncated_, step_info());
  }

  // What the last reset or step gave, for Python.
  const EnvStep& current() const { return steps_[now_]; }
  py::object obs() const { return to_python(current().obs, ex_.env->observation_spec()); }
  py::dict reset_info() const {
    py::dict info = info_of(current().signals, t_, {});
    info["seed"] = seed_;
    if (world_) info["world"] = *world_;
    return info;
  }
  py::dict step_info() const { return info_of(current().signals, t_, terms_); }

  // An info dict: each signal by name, each reward term as r_<name>, the step.
  py::dict info_of(const Signals& signals, std::int64_t step, const std::vector<double>& terms) const {
    py::dict info;
    const auto& names = ex_.env->signal_names();
    for (std::size_t i = 0; i < names.size(); ++i) info[py::str(names[i])] = signals[i];
    for (std::size_t i = 0; i < terms.size(); ++i) info[py::str("r_" + ex_.rewards[i].name)] = terms[i];
    info["step"] = step;
    return info;
  }
  double reward() const { return reward_; }
  bool terminated() const { return terminated_; }
  bool truncated() const { return truncated_; }
  bool ended() const { return ended_; }
  std::int64_t steps() const { return t_; }
  const std::vector<double>& terms() const { return terms_; }

  py::object render() const {
    const ObservationSpec& spec = env().observation_spec();
    if (!started_ || !spec.rgb.present()) return py::none();
    return array_of(steps_[now_].obs.rgb.data.data(), {spec.rgb.height, spec.rgb.width, 3});
  }

  void close() { ex_.env.reset(); }
  const Environment& env() const {
    if (!ex_.env) throw Error("the env is closed: make a new one");
    return *ex_.env;
  }
  const host::EnvWithRewards& built() const { return ex_; }

 private:
  host::EnvWithRewards ex_;
  EnvStep steps_[2];  // the step now and the one before, alternately (Trainer's way)
  int now_ = 0;
  Eigen::VectorXf action_;
  std::vector<double> terms_;
  double reward_ = 0;
  std::int64_t t_ = 0;
  std::uint64_t seed_ = 0;
  std::optional<std::uint64_t> world_;
  bool started_ = false, ended_ = false, terminated_ = false, truncated_ = false;
};

// n envs in n threads: env i is made, reset and stepped in its own thread alone (its OpenGL
// context is current there). Two ways to step them:
// - synchronous, Gymnasium's vector API: step() steps every env and returns when the last is
//   done; env 0's thread is the caller's. The GIL is released throughout, and the outputs go
//   straight into batch arrays: Python between the threads cost a third of the second core
//   (1.56x for two envs, where two threads of C++ give 1.94x).
// - asynchronous, EnvPool's send/recv (batch_size < n): every env has a thread of its own;
//   send() hands some envs their actions and returns at once, recv() returns the first
//   batch_size envs that are done. A synchronous step waits for the slower env of each step
//   (the one that crashed and resets, most often), which held two envs at 1.65x one env's
//   steps; here an env waits only for its own next action.
class Vector {
 public:
  Vector(const py::function& factory, int n, int batch_size)
      : n_(static_cast<std::size_t>(std::max(n, 1))),
        batch_(static_cast<std::size_t>(std::clamp(batch_size, 1, std::max(n, 1)))),
        async_(batch_ < n_),
        workers_(async_ ? n_ : n_ - 1) {
    if (n < 1) throw Error("a VectorEnv holds n >= 1 envs, not " + std::to_string(n));
    if (batch_size < 1 || batch_size > n) {
      throw Error("a VectorEnv's batch_size is from 1 to n (" + std::to_string(n) + "), not " +
                  std::to_string(batch_size));
    }
    for (std::size_t w = 0; w < workers_.size(); ++w) {
      workers_[w].announce = [this, i = env_of(w)] { ready(i); };
      workers_[w].thread = std::thread([&w = workers_[w]] { w.loop(); });
    }
    envs_.resize(n_);
    try {
      call([&](std::size_t i) { envs_[i] = factory(i); });
      for (const py::object& env : envs_) sessions_.push_back(env.attr("_session").cast<Session*>());
      check_alike();
    } catch (...) {
      stop_workers();  // a thread left running would end the process
      throw;
    }
    const Environment& first = sessions_[0]->env();
    actions_.assign(n_, Eigen::VectorXf(first.action_spec().size()));
    finals_.resize(n_);
    next_seeds_.resize(n_);
    in_flight_.assign(n_, false);
  }

  // The envs are closed each in its own thread (its OpenGL context is current there), so
  // an env of a VectorEnv is closed with it.
  ~Vector() {
    {
      py::gil_scoped_release free;
      try {
        drain();
        run_all([&](std::size_t i) { sessions_[i]->close(); });
      } catch (...) {  // a destructor does not throw; the envs die with the process
      }
    }
    stop_workers();
  }

  const std::vector<py::object>& envs() const { return envs_; }

  // fn(i) in env i's thread, for every i, the GIL taken there: resets, closing. What envs
  // were sent and not received is dropped first.
  py::list call_python(const py::function& fn) {
    {
      py::gil_scoped_release free;
      drain();
    }
    std::vector<py::object> out(n_);
    call([&](std::size_t i) { out[i] = fn(i); });
    py::list l;
    for (auto& o : out) l.append(o);
    return l;
  }

  // Every env steps with its row of `actions`; one that ends starts its next episode at
  // once with its seed from `next_seeds`.
  py::tuple step(const py::handle& actions, const std::vector<std::uint64_t>& next_seeds) {
    if (std::find(in_flight_.begin(), in_flight_.end(), true) != in_flight_.end()) {
      throw Error("step() while envs sent with send() are not yet received: recv() them first, or reset()");
    }
    std::vector<std::size_t> all(n_);
    std::iota(all.begin(), all.end(), 0);
    take_actions(actions, all, next_seeds);
    {
      py::gil_scoped_release free;
      run_all([&](std::size_t i) { step_env(i); });
    }
    return outputs(all);
  }

  // Asynchronous: every env starts an episode with its seed (and world), each in its own
  // thread; recv() returns their first observations, with reward 0.
  void start(const std::vector<std::uint64_t>& seeds, const std::vector<std::optional<std::uint64_t>>& worlds) {
    asynchronous("async_reset()");
    if (seeds.size() != n_ || worlds.size() != n_) throw Error("one seed and one world (or None) per env");
    {
      py::gil_scoped_release free;
      drain();
    }
    for (std::size_t i = 0; i < n_; ++i) {
      sessions_[i]->env();  // not closed
      in_flight_[i] = true;
      workers_[i].post(
          [this, i, seed = seeds[i], world = worlds[i]] {
            sessions_[i]->start(seed, world);
            finals_[i] = {0, false, false, 0, {}, {}};
          },
          true);
    }
  }

  // Asynchronous: the envs `ids` (received, not in flight) step with the rows of `actions`.
  void send(const py::handle& actions, const std::vector<std::size_t>& ids,
            const std::vector<std::uint64_t>& next_seeds) {
    asynchronous("send()");
    for (std::size_t k = 0; k < ids.size(); ++k) {
      if (ids[k] >= n_) throw Error("env_id " + std::to_string(ids[k]) + " is not an env of this VectorEnv");
      if (in_flight_[ids[k]] || std::find(ids.begin(), ids.begin() + static_cast<std::ptrdiff_t>(k), ids[k]) !=
                                    ids.begin() + static_cast<std::ptrdiff_t>(k)) {
        throw Error("env " + std::to_string(ids[k]) +
                    " was sent an action that recv() has not returned yet: one action an env, then recv()");
      }
    }
    take_actions(actions, ids, next_seeds);
    for (std::size_t i : ids) {
      in_flight_[i] = true;
      workers_[i].post([this, i] { step_env(i); }, true);
    }
  }

  // Asynchronous: the first batch_size envs done, their outputs as step()'s, with
  // infos["env_id"] naming them.
  py::tuple recv() {
    asynchronous("recv()");
    const auto sent = static_cast<std::size_t>(std::count(in_flight_.begin(), in_flight_.end(), true));
    if (sent < batch_) {
      throw Error("recv() returns batch_size = " + std::to_string(batch_) + " envs and " + std::to_string(sent) +
                  " are sent: send() more envs their actions first (or async_reset())");
    }
    std::vector<std::size_t> ids;
    {
      py::gil_scoped_release free;
      std::unique_lock lock(ready_m_);
      ready_cv_.wait(lock, [&] { return ready_.size() >= batch_; });
      ids.assign(ready_.begin(), ready_.begin() + static_cast<std::ptrdiff_t>(batch_));
      ready_.erase(ready_.begin(), ready_.begin() + static_cast<std::ptrdiff_t>(batch_));
    }
    std::exception_ptr first;
    for (std::size_t i : ids) {
      in_flight_[i] = false;
      std::exception_ptr e = workers_[i].wait();  // done already: its error, if it threw
      if (!first) first = e;
    }
    if (first) std::rethrow_exception(first);
    py::tuple out = outputs(ids);
    py::array_t<std::int64_t> env_id(static_cast<py::ssize_t>(ids.size()));
    for (std::size_t k = 0; k < ids.size(); ++k) env_id.mutable_at(static_cast<py::ssize_t>(k)) = static_cast<std::int64_t>(ids[k]);
    out[4].attr("__setitem__")("env_id", env_id);
    return out;
  }

 private:
  struct Final {  // what a step gave before an ended episode's reset
    double reward;
    bool terminated, truncated;
    std::int64_t steps;
    Observation obs;
    Signals signals;
  };

  // A thread that runs one job at a time. Each side spins a little before it sleeps: a
  // step lasts about a millisecond, and a sleeping thread's wake-up costs a tenth of that
  // (with sleeps at both ends two envs gave 1.64x one env, two C++ threads alone 1.92x).
  struct Worker {
    std::thread thread;
    std::mutex m;
    std::condition_variable cv;
    std::function<void()> job;
    std::function<void()> announce;  // called after a job posted with `tell`: "this env is ready"
    std::atomic<bool> posted = false, done = false;
    bool stop = false, tell = false;
    std::exception_ptr error;

    // Until `flag` is set: spinning for up to 200 µs, then asleep on the condition variable.
    void await(std::atomic<bool>& flag) {
      const auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(200);
      while (!flag.load(std::memory_order_acquire)) {
        if (std::chrono::steady_clock::now() < until) continue;
        std::unique_lock lock(m);
        cv.wait(lock, [&] { return flag.load(std::memory_order_acquire); });
      }
    }
    void set(std::atomic<bool>& flag) {
      {
        std::lock_guard lock(m);
        flag.store(true, std::memory_order_release);
      }
      cv.notify_all();
    }
    void post(std::function<void()> j, bool tell_when_done = false) {
      if (j)
        job = std::move(j);
      else
        stop = true;
      tell = tell_when_done;
      done.store(false, std::memory_order_relaxed);
      set(posted);
    }
    void loop() {
      for (;;) {
        await(posted);
        posted.store(false, std::memory_order_relaxed);
        if (stop) return;
        const bool told = tell;  // read before `done`: the next post may follow at once
        try {
          job();
        } catch (...) {
          error = std::current_exception();
        }
        set(done);
        if (told) announce();
      }
    }
    std::exception_ptr wait() {
      await(done);
      return std::exchange(error, nullptr);
    }
  };

  // The env worker w runs, and the worker of env i (none for env 0 when synchronous: the
  // caller's thread runs it).
  std::size_t env_of(std::size_t w) const { return async_ ? w : w + 1; }
  Worker* worker_of(std::size_t i) { return async_ ? &workers_[i] : i == 0 ? nullptr : &workers_[i - 1]; }

  void asynchronous(const char* what) const {
    if (!async_) {
      throw Error(std::string(what) + " is for a VectorEnv with batch_size < n (EnvPool's send/recv): this one, " +
                  "batch_size = n, steps every env at once with step()");
    }
  }

  void ready(std::size_t i) {
    {
      std::lock_guard lock(ready_m_);
      ready_.push_back(i);
    }
    ready_cv_.notify_one();
  }

  // Waits for the envs in flight and drops what they gave (the GIL released).
  void drain() {
    const auto sent = static_cast<std::size_t>(std::count(in_flight_.begin(), in_flight_.end(), true));
    {
      std::unique_lock lock(ready_m_);
      ready_cv_.wait(lock, [&] { return ready_.size() == sent; });  // an env in flight announces once
      ready_.clear();
    }
    for (std::size_t i = 0; i < n_; ++i) {
      if (!in_flight_[i]) continue;
      workers_[i].wait();  // its error, if any, goes with what it gave
      in_flight_[i] = false;
    }
  }

  // Checks the rows of `actions`, one an env of `ids`, into those envs' actions.
  void take_actions(const py::handle& actions, const std::vector<std::size_t>& ids,
                    const std::vector<std::uint64_t>& next_seeds) {
    const ActionSpec& spec = sessions_[0]->env().action_spec();
    auto a = checked_array<float>(actions, "the actions", {static_cast<py::ssize_t>(ids.size()), spec.size()}, false);
    if (next_seeds.size() != ids.size()) throw Error("one next seed per env");
    for (std::size_t k = 0; k < ids.size(); ++k) {
      sessions_[ids[k]]->can_step();
      checked_action(a.data() + k * static_cast<std::size_t>(spec.size()), spec, actions_[ids[k]]);
    }
    for (std::size_t k = 0; k < ids.size(); ++k) next_seeds_[ids[k]] = next_seeds[k];
  }

  // Env i steps with its action; if the episode ends, its next one starts at once.
  void step_env(std::size_t i) {
    Session& s = *sessions_[i];
    s.advance(actions_[i]);
    Final& f = finals_[i];
    f = {s.reward(), s.terminated(), s.truncated(), s.steps(), {}, {}};
    if (s.ended()) {
      f.obs = s.current().obs;
      f.signals = s.current().signals;
      s.start(next_seeds_[i], std::nullopt);
    }
  }

  void check_alike() const {
    const Environment& first = sessions_[0]->env();
    for (Session* s : sessions_) {
      const ObservationSpec& o = s->env().observation_spec();
      if (o.feature_names != first.observation_spec().feature_names || !(o.rgb == first.observation_spec().rgb) ||
          !(o.depth == first.observation_spec().depth) || s->env().action_spec().names != first.action_spec().names ||
          s->env().signal_names() != first.signal_names() ||
          s->built().rewards.size() != sessions_[0]->built().rewards.size()) {
        throw Error("a VectorEnv's envs must be alike: the same observation, actions, signals and reward terms");
      }
    }
  }

  void stop_workers() {
    for (Worker& w : workers_) w.post(nullptr);
    py::gil_scoped_release free;  // a worker may be waiting for the GIL to finish a job
    for (Worker& w : workers_) w.thread.join();
  }

  // job(i) in every env's thread (env 0's in this one when synchronous); the first error
  // is rethrown.
  void run_all(const std::function<void(std::size_t)>& job) {
    for (std::size_t i = 0; i < n_; ++i) {
      if (Worker* w = worker_of(i)) w->post([&job, i] { job(i); });
    }
    std::exception_ptr first;
    if (!async_) {
      try {
        job(0);
      } catch (...) {
        first = std::current_exception();
      }
    }
    for (Worker& w : workers_) {
      std::exception_ptr e = w.wait();
      if (!first) first = e;
    }
    if (first) std::rethrow_exception(first);
  }

  // job(i) that calls Python: the GIL released here, taken in each thread.
  void call(const std::function<void(std::size_t)>& job) {
    py::gil_scoped_release free;
    run_all([&](std::size_t i) {
      py::gil_scoped_acquire gil;
      job(i);
    });
  }

  // step()'s outputs for the envs `ids`, row k being env ids[k]'s.
  py::tuple outputs(const std::vector<std::size_t>& ids) const {
    const std::size_t n = ids.size();
    const Session& s0 = *sessions_[0];
    const ObservationSpec& o = s0.env().observation_spec();
    const auto N = static_cast<py::ssize_t>(n);
    py::array_t<float> features({N, static_cast<py::ssize_t>(o.features())});
    py::array_t<std::uint8_t> rgb(o.rgb.present() ? std::vector<py::ssize_t>{N, o.rgb.height, o.rgb.width, 3}
                                                  : std::vector<py::ssize_t>{0});
    py::array_t<float> depth(o.depth.present() ? std::vector<py::ssize_t>{N, o.depth.height, o.depth.width}
                                               : std::vector<py::ssize_t>{0});
    py::array_t<double> reward(N);
    py::array_t<bool> terminated(N), truncated(N), ended(N);
    const auto& signal_names = s0.env().signal_names();
    const auto& terms = s0.built().rewards;
    std::vector<py::array_t<double>> signals, term_values;
    for (std::size_t k = 0; k < signal_names.size(); ++k) signals.emplace_back(N);
    for (std::size_t k = 0; k < terms.size(); ++k) term_values.emplace_back(N);
    py::array_t<std::int64_t> step(N);
    bool any_ended = false;
    for (std::size_t i = 0; i < n; ++i) {
      const Session& s = *sessions_[ids[i]];
      const Final& f = finals_[ids[i]];
      const Observation& obs = s.current().obs;
      std::memcpy(features.mutable_data(i), obs.features.data(), sizeof(float) * obs.features.size());
      if (o.rgb.present()) std::memcpy(rgb.mutable_data(i), obs.rgb.data.data(), obs.rgb.data.size());
      if (o.depth.present())
        std::memcpy(depth.mutable_data(i), obs.depth.data.data(), sizeof(float) * obs.depth.data.size());
      reward.mutable_at(i) = f.reward;
      terminated.mutable_at(i) = f.terminated;
      truncated.mutable_at(i) = f.truncated;
      ended.mutable_at(i) = f.terminated || f.truncated;
      any_ended |= f.terminated || f.truncated;
      const Signals& sig = (f.terminated || f.truncated) ? f.signals : s.current().signals;
      for (std::size_t k = 0; k < sig.size(); ++k) signals[k].mutable_at(i) = sig[k];
      for (std::size_t k = 0; k < terms.size(); ++k) term_values[k].mutable_at(i) = s.terms()[k];
      step.mutable_at(i) = f.steps;
    }
    py::dict infos;
    auto put = [&](const std::string& key, py::object values, py::object mask) {
      infos[py::str(key)] = std::move(values);
      infos[py::str("_" + key)] = std::move(mask);
    };
    // Every env has every signal and term: one read-only mask serves their "_key"s.
    py::array_t<bool> every(N);
    std::fill(every.mutable_data(), every.mutable_data() + N, true);
    every.attr("setflags")("write"_a = false);
    auto ones = [&] { return every; };
    for (std::size_t k = 0; k < signal_names.size(); ++k) put(signal_names[k], signals[k], ones());
    for (std::size_t k = 0; k < terms.size(); ++k) put("r_" + terms[k].name, term_values[k], ones());
    put("step", step, ones());
    if (any_ended) {
      py::module_ np = py::module_::import("numpy");
      py::array finals = np.attr("empty")(N, "dtype"_a = "object"),
                final_infos = np.attr("empty")(N, "dtype"_a = "object");
      py::array_t<std::uint64_t> seeds(N);
      for (std::size_t i = 0; i < n; ++i) {
        const Final& f = finals_[ids[i]];
        seeds.mutable_at(i) = ended.at(i) ? next_seeds_[ids[i]] : 0;
        if (!ended.at(i)) continue;
        finals.attr("__setitem__")(i, to_python(f.obs, o));
        const Session& s = *sessions_[ids[i]];
        final_infos.attr("__setitem__")(i, s.info_of(f.signals, f.steps, s.terms()));
      }
      put("final_observation", finals, ended);
      put("final_info", final_infos, ended);
      put("seed", seeds, ended);
    }
    py::object observations = features;
    if (o.rgb.present() || o.depth.present()) {
      py::dict d;
      d["features"] = features;
      if (o.rgb.present()) d["rgb"] = rgb;
      if (o.depth.present()) d["depth"] = depth;
      observations = d;
    }
    return py::make_tuple(observations, reward, terminated, truncated, infos);
  }

  const std::size_t n_, batch_;
  const bool async_;
  std::vector<Worker> workers_;
  std::vector<py::object> envs_;
  std::vector<Session*> sessions_;
  std::vector<Eigen::VectorXf> actions_;
  std::vector<Final> finals_;
  std::vector<std::uint64_t> next_seeds_;  // each env's next episode's seed, should this step end one
  std::vector<bool> in_flight_;           // sent (or started) and not yet received
  std::mutex ready_m_;
  std::condition_variable ready_cv_;
  std::vector<std::size_t> ready_;  // envs done and not yet received, in the order they were done
};


// An agent plugin's deterministic policy, as a config builds it: `role` "agent" (with
// `trained`, its weights from the run folder's checkpoint.bin) or "exploration.guide" (a
// scripted guide, such as the pilot, which has no weights).
class Policy {
 public:
  Policy(const std::string& config_or_run, const std::vector<std::string>& sets, const std::string& role, bool trained)
      : ex_(host::build_experiment(host::load_config(config_or_run, sets), python_log())),
        action_(ex_.env->action_spec().size()),
        stack_(ex_.env->observation_spec(), static_cast<int>(ex_.spec.run.frame_stack)) {
    obs_.resize(ex_.env->observation_spec());
    seen_.resize(stack_.spec());
    if (role == "exploration.guide") {
      if (!ex_.guide) throw Error(config_or_run + " has no exploration.guide");
      agent_ = ex_.guide;
      name_ = ex_.spec.guide->name();
    } else if (role == "agent") {
      agent_ = ex_.agent;
      name_ = ex_.spec.agent.name();
    } else {
      throw Error("a policy's role is 'agent' or 'exploration.guide', not '" + shorten(role) + "'");
    }
    if (trained) {
      host::TrainerState state;
      if (!host::read_checkpoint(config_or_run, state, *ex_.agent, nullptr)) {
        throw Error(config_or_run + " holds no checkpoint.bin: name the folder of a vnhost run");
      }
      episodes_ = state.totals.episodes;
    }
  }

  py::array_t<float> operator()(const py::handle& obs) {
    from_python(obs, ex_.env->observation_spec(), obs_);
    {
      py::gil_scoped_release free;
      // With run.frame_stack the agent reads the env's last frames, as in training.
      if (stack_.active()) stack_.push(obs_, seen_);
      agent_->policy(stack_.active() ? seen_ : obs_, action_);
    }
    return array_of(action_.data(), {action_.size()});
  }

  void begin_episode(std::uint64_t seed) {
    stack_.reset();
    agent_->begin_episode(seed);
  }
  std::int64_t episodes() const { return episodes_; }
  const std::string& agent() const { return name_; }

 private:
  host::Experiment ex_;
  std::shared_ptr<Agent> agent_;
  std::string name_;
  Observation obs_;
  Eigen::VectorXf action_;
  host::FrameStack stack_;
  Observation seen_;  // obs_ with the frames before it, with run.frame_stack
  std::int64_t episodes_ = 0;
};

// Reward terms on their own, over signals a Python world publishes by name.
class Rewards {
 public:
  Rewards(const std::string& yaml, const std::vector<std::string>& signals)
      : signals_(signals),
        terms_(host::build_rewards(host::read_spec(config_from(yaml, true, "viznav.Rewards", {}), host::Sections::rewards), signals, "the signals given",
                                   python_log())) {}

  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& w : terms_) out.push_back(w.name);
    return out;
  }
  void reset() {
    for (auto& w : terms_) w.term->reset();
  }
  py::tuple compute(const std::vector<double>& now, const std::vector<double>& before) {
    for (const auto* s : {&now, &before}) {
      if (s->size() != signals_.size()) {
        throw Error("signals must be " + std::to_string(signals_.size()) + " numbers, one per name given, not " +
                    std::to_string(s->size()));
      }
    }
    double r = 0;
    py::dict each;
    for (const auto& w : terms_) {
      const double term = w.term->compute(now, before);
      each[py::str(w.name)] = term;
      r += w.weight * term;
    }
    return py::make_tuple(r, each);
  }

 private:
  std::vector<std::string> signals_;
  std::vector<host::WeightedTerm> terms_;
};

// A YAML tree as Python values: maps, lists, and scalars as YAML reads them (bool, int,
// float, null, else str).
py::object to_python(const YAML::Node& node) {
  if (node.IsMap()) {
    py::dict d;
    for (const auto& kv : node) d[py::str(kv.first.Scalar())] = to_python(kv.second);
    return std::move(d);
  }
  if (node.IsSequence()) {
    py::list l;
    for (const auto& item : node) l.append(to_python(item));
    return std::move(l);
  }
  if (!node.IsScalar() || node.Tag() == "~") return py::none();
  const std::string& text = node.Scalar();
  bool b = false;
  long long i = 0;
  double x = 0;
  if (node.Tag() != "!" && YAML::convert<bool>::decode(node, b) && (text == "true" || text == "false"))
    return py::bool_(b);
  if (node.Tag() != "!" && YAML::convert<long long>::decode(node, i)) return py::int_(i);
  if (node.Tag() != "!" && YAML::convert<double>::decode(node, x)) return py::float_(x);
  return py::str(text);
}

py::dict spec_of(const Environment& env) {
  const ObservationSpec& o = env.observation_spec();
  const ActionSpec& a = env.action_spec();
  py::dict d;
  d["feature_names"] = o.feature_names;
  d["rgb"] = o.rgb.present() ? py::object(py::make_tuple(o.rgb.height, o.rgb.width, 3)) : py::none();
  d["depth"] = o.depth.present() ? py::object(py::make_tuple(o.depth.height, o.depth.width)) : py::none();
  d["depth_max"] = o.depth_max;
  d["action_names"] = a.names;
  d["action_low"] = array_of(a.low.data(), {a.size()});
  d["action_high"] = array_of(a.high.data(), {a.size()});
  d["signal_names"] = env.signal_names();
  return d;
}

}  // namespace
}  // namespace vn::python

PYBIND11_MODULE(_viznav, m) {
  using namespace vn::python;
  m.doc() = "VizNav's C++ core; use the viznav package, not this module";
  py::register_exception<vn::Error>(m, "Error", PyExc_ValueError);

  m.def("resolved_config", [](const std::string& path, const std::vector<std::string>& sets) {
    return to_python(vn::host::resolved_config(vn::host::read_spec(vn::host::load_config(path, sets))));
  });

  py::class_<Session>(m, "Session")
      .def_static("from_text",
                  [](const std::string& yaml, const std::string& name, const std::vector<std::string>& sets) {
                    return Session::from(yaml, true, name, sets);
                  })
      .def_static("from_file",
                  [](const std::string& path, const std::vector<std::string>& sets) {
                    return Session::from(path, false, path, sets);
                  })
      .def("reset", &Session::reset, py::arg("seed"), py::arg("world") = py::none())
      .def("step", &Session::step)
      .def("render", &Session::render)
      .def("close", &Session::close)
      .def("vnhost_episode", &Session::vnhost_episode)
      .def_property_readonly("spec", [](const Session& s) { return spec_of(s.env()); })
      .def_property_readonly("env_name", [](const Session& s) { return s.built().spec.env.name(); })
      .def_property_readonly("max_steps", [](const Session& s) { return s.built().spec.run.max_steps; })
      .def_property_readonly("reward_names", [](const Session& s) {
        std::vector<std::string> names;
        for (const auto& w : s.built().rewards) names.push_back(w.name);
        return names;
      });

  py::class_<Vector>(m, "Vector")
      .def(py::init<const py::function&, int, int>())
      .def_property_readonly("envs", &Vector::envs)
      .def("call", &Vector::call_python)
      .def("step", &Vector::step)
      .def("start", &Vector::start)
      .def("send", &Vector::send)
      .def("recv", &Vector::recv);

  py::class_<Policy>(m, "Policy")
      .def(py::init<const std::string&, const std::vector<std::string>&, const std::string&, bool>())
      .def("__call__", &Policy::operator())
      .def("begin_episode", &Policy::begin_episode)
      .def_property_readonly("episodes_trained", &Policy::episodes)
      .def_property_readonly("agent", &Policy::agent);

  py::class_<Rewards>(m, "Rewards")
      .def(py::init<const std::string&, const std::vector<std::string>&>())
      .def_property_readonly("names", &Rewards::names)
      .def("reset", &Rewards::reset)
      .def("compute", &Rewards::compute);
}
