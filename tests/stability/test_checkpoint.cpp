// The scene's checkpoint continues bit for bit, and a checkpoint that is corrupt, truncated
// or another run's is refused with a CheckpointError saying so.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "harness/checkpoint.hpp"
#include "solver/coupling/friction_coupling.hpp"
#include "solver/fluid/fluid_effect.hpp"
#include "solver/membrane/cell_points.hpp"
#include "solver/membrane/membrane_effect.hpp"
#include "solver/mesh/make_sphere.hpp"
#include "tests/stability/stability_support.hpp"

namespace cytosol::stability {
namespace {
namespace fs = std::filesystem;
using harness::CheckpointError;
using harness::CheckpointIdentity;
using harness::PointCheckpoint;
using nlohmann::json;

// A membrane sphere launched through a periodic fluid: every kind of state a scene holds.
std::unique_ptr<Scene> launched_sphere() {
  auto s = std::make_unique<Scene>();
  s->world.domain.length_um = Vec3::Constant(8.0);
  FluidParams p;
  p.n = {8, 8, 8};
  auto& fluid = s->add(std::make_unique<FluidEffect>(make_fluid(p))).fluid();
  const Mesh sphere = make_sphere(2.0, 162);
  const Vec3 centre[] = {Vec3::Constant(4.0)};
  s->world.points.push_back(make_cell_points(sphere, centre, "cell"));
  s->add(std::make_unique<MembraneEffect>(MembraneModel(sphere, paper_sphere_params()), 0, 1));
  s->add(std::make_unique<FrictionCoupling>(fluid, LatticeUnits(1.0, 0.05, 1.0))).couple(0, 0.5);
  for (auto& v : s->world.points[0].v) v = Vec3(0.01, 0.002, 0);
  return s;
}

std::string state_of(const Scene& s) {
  std::ostringstream out;
  s.save_state(out);
  return std::move(out).str();
}

TEST(SceneState, ContinuesBitForBit) {
  auto a = launched_sphere();
  a->run(50);
  const std::string saved = state_of(*a);
  a->run(50);
  auto b = launched_sphere();
  std::istringstream in(saved);
  b->load_state(in);
  EXPECT_EQ(b->world.step, 50);
  b->run(50);
  EXPECT_EQ(state_of(*a), state_of(*b));  // positions, velocities, forces and populations
}

TEST(SceneState, RefusesASceneBuiltDifferently) {
  auto a = launched_sphere();
  std::istringstream in(state_of(*a));
  Scene other;
  other.world.points.push_back(a->world.points[0]);
  try {
    other.load_state(in);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("does not match this scene"), std::string::npos)
        << e.what();
  }
}

class PointCheckpointFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("cytosol-checkpoint-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    path_ = (dir_ / "case.quick.point0.ckpt").string();
    PointCheckpoint cp(path_, id_, {.wall_s = 0, .steps = 10}, false);
    auto s = launched_sphere();
    s->run(10);
    cp.boundary(*s, "drift", {{"samples", 3}});
    ASSERT_EQ(cp.saves(), 1);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string refusal(const CheckpointIdentity& id) {
    try {
      PointCheckpoint cp(path_, id, {}, true);
      auto s = launched_sphere();
      cp.resume(*s, "drift");
    } catch (const CheckpointError& e) {
      return e.what();
    }
    return "accepted";
  }
  void overwrite_byte(std::streamoff from_end) {
    std::fstream f(path_, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(-from_end, std::ios::end);
    f.put('\x7f');
  }
  fs::path dir_;
  std::string path_;
  CheckpointIdentity id_{"case", "0123456789abcdef", "abc"};
};

TEST_F(PointCheckpointFile, ResumesTheSavedStageOnce) {
  PointCheckpoint cp(path_, id_, {}, true);
  EXPECT_EQ(cp.pending_stage(), "drift");
  auto s = launched_sphere();
  EXPECT_TRUE(cp.resume(*s, "other").is_null());
  EXPECT_EQ(cp.resume(*s, "drift"), json({{"samples", 3}}));
  EXPECT_EQ(s->world.step, 10);
  EXPECT_TRUE(cp.resume(*s, "drift").is_null());
}

TEST_F(PointCheckpointFile, ASecondSceneCountsItsStepsFromZero) {
  // drag_in_suspension's suspension follows its empty box, whose last save was at a later step.
  PointCheckpoint cp(path_, id_, {.wall_s = 0, .steps = 10}, false);
  auto first = launched_sphere();
  first->run(30);
  cp.boundary(*first, "empty_box", {});
  ASSERT_EQ(cp.saves(), 1);
  auto second = launched_sphere();
  second->run(5);
  cp.boundary(*second, "suspension", {});
  EXPECT_EQ(cp.saves(), 1);
  second->run(5);
  cp.boundary(*second, "suspension", {});
  EXPECT_EQ(cp.saves(), 2);
}

TEST_F(PointCheckpointFile, RefusesAnotherRunsCheckpoint) {
  EXPECT_NE(refusal({"case", "fedcba9876543210", "abc"}).find("checkpoint parameters_hash is"),
            std::string::npos);
  EXPECT_NE(refusal({"other", "0123456789abcdef", "abc"}).find("checkpoint case is"),
            std::string::npos);
  EXPECT_NE(refusal({"case", "0123456789abcdef", "def"}).find("checkpoint commit is"),
            std::string::npos);
}

TEST_F(PointCheckpointFile, RefusesACorruptOrTruncatedCheckpoint) {
  overwrite_byte(100);
  EXPECT_NE(refusal(id_).find("corrupt"), std::string::npos) << refusal(id_);
  fs::resize_file(path_, fs::file_size(path_) / 2);
  EXPECT_NE(refusal(id_).find("corrupt"), std::string::npos) << refusal(id_);
  std::ofstream(path_) << "hello\n";
  EXPECT_NE(refusal(id_).find("not a cytosol checkpoint"), std::string::npos) << refusal(id_);
}

}  // namespace
}  // namespace cytosol::stability
