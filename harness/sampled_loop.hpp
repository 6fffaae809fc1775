#pragma once
// A protocol's sampling loop, resumable: `samples` runs of `every` steps, each followed by the
// protocol's sample. The loop owns the progress, the checkpoint at each boundary and the resume
// under its stage name (harness/checkpoint.hpp). What the loop carries from one sample to the
// next is one struct the protocol declares once with its JSON fields
// (NLOHMANN_DEFINE_TYPE_INTRUSIVE), so that the checkpoint saves and loads all of it:
//
//   struct Drift { json series; NLOHMANN_DEFINE_TYPE_INTRUSIVE(Drift, series) };
//   Drift state;
//   SampledLoop loop(scene, progress, "drift", state);  // once the scene is built
//   if (!loop.resumed()) first_sample();
//   loop.run(samples, every, [&](std::int64_t i) { ... });
#include <cstdint>
#include <string>

#include "harness/checkpoint.hpp"
#include "harness/progress.hpp"
#include "solver/scene/scene.hpp"

namespace cytosol::harness {

template <class State>
class SampledLoop {
 public:
  // When a checkpoint of `stage` waits: loads the scene and `state` from it.
  SampledLoop(Scene& scene, Progress& progress, std::string stage, State& state)
      : scene_(scene), progress_(progress), stage_(std::move(stage)), state_(state) {
    if (const json loop = progress_.checkpoint().resume(scene_, stage_); !loop.is_null()) {
      loop.at("samples_done").get_to(done_);
      loop.at("state").get_to(state_);
      resumed_ = true;
    }
  }
  bool resumed() const { return resumed_; }

  // Runs the samples not yet done; sample(i) after the steps of sample i (0-based).
  template <class Sample>
  void run(std::int64_t samples, std::int64_t every, Sample&& sample) {
    progress_.begin(samples * every);
    for (std::int64_t& i = done_; i < samples;) {
      scene_.run(every);
      sample(i);
      ++i;
      progress_.update(i * every);
      progress_.checkpoint().boundary(scene_, stage_, {{"samples_done", i}, {"state", state_}});
    }
  }

 private:
  Scene& scene_;
  Progress& progress_;
  std::string stage_;
  State& state_;
  std::int64_t done_ = 0;
  bool resumed_ = false;
};

}  // namespace cytosol::harness
