#include "sim/bench/bench.h"

#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "sim/io/output_dir.h"
#include "sim/render/osmesa_context.h"
#include "sim/render/scene_renderer.h"
#include "sim/render/video_encoder.h"
#include "sim/runner/run.h"

namespace mocaman {
namespace {

using Clock = std::chrono::steady_clock;

struct Stat {
  std::vector<double> v;
  double median() const {
    std::vector<double> s = v;
    std::sort(s.begin(), s.end());
    return s.empty() ? 0.0 : (s.size() % 2 ? s[s.size() / 2] : 0.5 * (s[s.size() / 2 - 1] + s[s.size() / 2]));
  }
  double min() const { return v.empty() ? 0.0 : *std::min_element(v.begin(), v.end()); }
  double max() const { return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()); }
};

std::string fmt(const Stat& s, double scale, const char* unit) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%8.2f %s  [%.2f, %.2f]", s.median() * scale, unit, s.min() * scale, s.max() * scale);
  return buf;
}

// The state and inputs of every step, to replay bare mj_step on exactly this trajectory.
struct Recorder : RunObserver {
  const mjModel* m = nullptr;
  std::vector<double> state;                       // qpos, qvel, act, qacc_warmstart, time after each step
  std::vector<double> inputs;                      // ctrl, xfrc_applied of each step
  std::vector<mjtByte> eq;                         // eq_active of each step
  size_t state_size = 0, input_size = 0, neq = 0;  // sizes kept: the run's model goes with the run
  void start(const mjModel* model, const mjData* d) {
    m = model;
    neq = static_cast<size_t>(m->neq);
    state_size = static_cast<size_t>(m->nq + 2 * m->nv + m->na + 1);
    input_size = static_cast<size_t>(m->nu + 6 * m->nbody);
    push(d);
  }
  void push(const mjData* d) {
    state.insert(state.end(), d->qpos, d->qpos + m->nq);
    state.insert(state.end(), d->qvel, d->qvel + m->nv);
    state.insert(state.end(), d->act, d->act + m->na);
    state.insert(state.end(), d->qacc_warmstart, d->qacc_warmstart + m->nv);
    state.push_back(d->time);
  }
  void onStep(const StepSnapshot& snap) override {
    const mjData* d = snap.data;
    inputs.insert(inputs.end(), d->ctrl, d->ctrl + m->nu);
    inputs.insert(inputs.end(), d->xfrc_applied, d->xfrc_applied + 6 * m->nbody);
    eq.insert(eq.end(), snap.model->eq_active, snap.model->eq_active + m->neq);
    push(d);
  }
  size_t steps() const { return neq ? eq.size() / neq : inputs.size() / input_size; }
};

double replayBareSteps(const Recorder& rec, mjModel* m, mjData* d) {
  const size_t n = rec.steps();
  const auto t0 = Clock::now();
  for (size_t k = 0; k < n; ++k) {
    const double* s = rec.state.data() + k * rec.state_size;
    mju_copy(d->qpos, s, m->nq);
    mju_copy(d->qvel, s + m->nq, m->nv);
    mju_copy(d->act, s + m->nq + m->nv, m->na);
    mju_copy(d->qacc_warmstart, s + m->nq + m->nv + m->na, m->nv);
    d->time = s[rec.state_size - 1];
    const double* in = rec.inputs.data() + k * rec.input_size;
    mju_copy(d->ctrl, in, m->nu);
    mju_copy(d->xfrc_applied, in + m->nu, 6 * m->nbody);
    std::copy(rec.eq.begin() + static_cast<long>(k) * m->neq, rec.eq.begin() + static_cast<long>(k + 1) * m->neq,
              m->eq_active);
    mj_step(m, d);
  }
  return std::chrono::duration<double>(Clock::now() - t0).count() / static_cast<double>(n);
}

// Renders `frames` frames, 1/30 s of simulated time apart, optionally streaming them to an encoder.
struct FrameTimer : RunObserver {
  SceneRenderer* renderer = nullptr;
  VideoEncoder* encoder = nullptr;
  int frames = 0, taken = 0;
  double seconds = 0.0;
  std::vector<uint8_t> rgb;
  void onStep(const StepSnapshot& snap) override {
    if (taken >= frames || snap.time_s + 1e-9 < taken / 30.0) return;
    const auto t0 = Clock::now();
    renderer->render(snap, rgb);
    if (encoder) encoder->push(rgb.data());
    seconds += std::chrono::duration<double>(Clock::now() - t0).count();
    ++taken;
  }
};

}  // namespace

int runBench(const BenchOptions& o, std::ostream& out) {
  if (o.steps < 100) throw ConfigError("--steps must be >= 100");
  if (o.repeats < 1) throw ConfigError("--repeats must be >= 1");
  const Scenario full = loadScenario(o.scenario);
  const double dt = 0.001;
  ScenarioOverrides ov;
  ov.set = {"duration_s=" + std::to_string(std::min(full.duration_s, static_cast<double>(o.steps) * dt))};
  const Scenario sc = loadScenario(o.scenario, ov);
  const std::string tmp =
      std::filesystem::temp_directory_path().string() + "/mocaman_bench_" + std::to_string(::getpid());

  Stat bare, loop, controller, physics, human, io, task, log, rtf;
  Recorder rec;
  for (int r = 0; r < o.repeats; ++r) {
    prepareOutputDir(tmp, true);
    RunProfile prof;
    RunOptions opt;
    opt.output_dir = tmp;  // logging at the default rate, as a user's run
    opt.profile = &prof;
    if (r == 0) opt.observer = &rec;
    Run run(sc, opt);
    if (r == 0) rec.start(run.world().model(), run.world().data());
    const RunResult res = run.execute();
    const double n = static_cast<double>(prof.ticks);
    loop.v.push_back(res.wall_time_s / n);
    controller.v.push_back(prof.controller_s / n);
    physics.v.push_back(prof.physics_s / n);
    human.v.push_back(prof.human_s / n);
    io.v.push_back(prof.world_io_s / n);
    task.v.push_back(prof.task_s / n);
    log.v.push_back((prof.log_s + prof.other_s) / n);
  }
  // Bare physics on the recorded trajectory, same model file.
  MjModelPtr m = loadMjModel(sc.world.model_path);
  MjDataPtr d(mj_makeData(m.get()));
  for (int r = 0; r < o.repeats; ++r) bare.v.push_back(replayBareSteps(rec, m.get(), d.get()));
  // Real-time factor of the whole scenario, headless, files written.
  for (int r = 0; r < std::min(o.repeats, 3); ++r) {
    prepareOutputDir(tmp, true);
    RunOptions opt;
    opt.output_dir = tmp;
    const RunResult res = Run(full, opt).execute();
    rtf.v.push_back(res.sim_time_s / res.wall_time_s);
  }

  char line[256];
  out << "mocaman bench: " << sc.name << ", " << rec.steps() << " steps of " << dt * 1e3 << " ms, " << o.repeats
      << " repeats (median [min, max])\n";
  out << "  (a) bare mj_step             " << fmt(bare, 1e6, "us/step") << "\n";
  out << "  (b) closed loop              " << fmt(loop, 1e6, "us/step") << "\n";
  std::snprintf(line, sizeof line, "      ratio (b)/(a)            %8.3f\n", loop.median() / bare.median());
  out << line;
  std::snprintf(line, sizeof line,
                "      of which: physics %.2f, controller %.2f, human %.2f, drivers %.2f, task %.2f, "
                "logging+metrics %.2f us\n",
                physics.median() * 1e6, controller.median() * 1e6, human.median() * 1e6, io.median() * 1e6,
                task.median() * 1e6, log.median() * 1e6);
  out << line;
  out << "  (c) controller update        " << fmt(controller, 1e6, "us/tick") << "\n";
  out << "  (d) real-time factor (" << full.name << ", " << full.duration_s << " s)  " << fmt(rtf, 1.0, "x") << "\n";

  if (o.video) {
    OsMesaContext gl(o.width, o.height);
    RenderOptions ro;
    ro.width = o.width;
    ro.height = o.height;
    Stat render_only, render_encode;
    for (int r = 0; r < std::min(o.repeats, 3); ++r) {
      for (bool encode : {false, true}) {
        SceneRenderer renderer(m.get(), ro);
        std::unique_ptr<VideoEncoder> enc;
        if (encode) enc = std::make_unique<VideoEncoder>(tmp + "/bench.mp4", o.width, o.height, 30);
        FrameTimer timer;
        timer.renderer = &renderer;
        timer.encoder = enc.get();
        timer.frames = o.frames;
        RunOptions opt;
        opt.observer = &timer;
        ScenarioOverrides vov;
        vov.set = {"duration_s=" + std::to_string(o.frames / 30.0 + 0.05)};
        Run(loadScenario(o.scenario, vov), opt).execute();
        double seconds = timer.seconds;
        if (enc) {
          const auto t0 = Clock::now();
          enc->finish();
          seconds += std::chrono::duration<double>(Clock::now() - t0).count();
        }
        (encode ? render_encode : render_only).v.push_back(timer.taken / seconds);
      }
    }
    out << "  video " << o.width << "x" << o.height << ": render only    " << fmt(render_only, 1.0, "fps") << "\n";
    out << "  video " << o.width << "x" << o.height << ": render+encode  " << fmt(render_encode, 1.0, "fps") << "\n";
    std::snprintf(line, sizeof line, "      ratio render+encode / render only  %.3f   (%s)\n",
                  render_encode.median() / render_only.median(), gl.renderer().c_str());
    out << line;
  }
  std::filesystem::remove_all(tmp);
  return 0;
}

}  // namespace mocaman
