// Seed trajectories (paper §VI-A): straight lines in configuration space from a
// start sampled uniformly on the constraint surface (by IK, collision-free) to the
// scene's common goal. Stored as YAML in scenes/seeds/<scene>.yaml; runs read the
// committed files so that every result can be reproduced.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tasks/context.h"
#include "tasks/surface.h"

namespace pgb {

struct Seed {
  int id = 0;
  SurfacePoint point;  ///< where on the constraint surface the start lies
  Pose2 object;        ///< the object's planar pose there (world)
  VecX start;          ///< start configuration, rad
};

struct SeedSet {
  std::string scene;
  std::uint64_t rng_seed = 0;
  VecX goal;                ///< common goal configuration, rad
  std::vector<Seed> seeds;  ///< uniformly sampled starts
  int rejected = 0;         ///< samples without a collision-free IK solution
};

/// Samples `count` seeds; throws std::runtime_error when the goal is unreachable or
/// fewer than `count` starts are found within 100 * count samples.
SeedSet sampleSeeds(const TaskContext& ctx, int count, std::uint64_t rng_seed);

/// One start drawn uniformly on the constraint surface with a collision-free grasp (IK from
/// `ik_seed`, then random restarts), trying at most `draws` surface points; nullopt when none
/// of them has one. sampleSeeds() draws its seeds this way.
std::optional<Seed> sampleSeed(const TaskContext& ctx, Rng& rng, const VecX& ik_seed,
                               KinematicsData& data, int draws = 100);

/// Straight line a -> b with n >= 2 waypoints (rows).
MatX straightLine(const VecX& a, const VecX& b, int n);

/// Writes the seed file (YAML, 17 significant digits so it reloads exactly).
void writeSeeds(const SeedSet& set, const std::string& path);
/// Reads and validates a seed file against the scene (name, DOF, surfaces, limits).
/// Throws InputError naming file:line:column and the key.
SeedSet loadSeeds(const std::string& path, const TaskContext& ctx);

}  // namespace pgb
