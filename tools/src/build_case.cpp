#include "inundate/tools/build_case.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>

#include "case_json.hpp"
#include "inundate/scenarios/scenario_loader.hpp"
#include "inundate/simulation/io/case_file.hpp"
#include "inundate/tools/scenario_hash.hpp"
#include "preview_png.hpp"
#include "process_memory.hpp"

namespace inundate::tools {
namespace {

namespace fs = std::filesystem;
namespace sc = scenarios;

// Measured by `inundate bench` on the 2-core reference machine (README, "Benchmark"): a 3D step costs
// about 1.1e-5 s per particle including the PPE, and a run needs about 1800 bytes per particle.
constexpr double kSecondsPerParticleStep = 1.1e-5;
constexpr double kBytesPerParticle = 1800.0;

void collect_files(const sc::Scenario& s, const std::vector<sc::SceneNode>& nodes, std::vector<std::string>& files) {
  for (const sc::SceneNode& n : nodes) {
    std::string file;
    if (n.type == sc::NodeType::Terrain && n.terrain.source == sc::TerrainSource::Raster) file = n.terrain.file;
    if (n.type == sc::NodeType::Buildings) file = n.buildings.file;
    if (n.type == sc::NodeType::Mesh) file = n.mesh.file;
    if (n.type == sc::NodeType::Debris && n.debris.shape == sc::DebrisShape::Mesh) file = n.debris.file;
    if (!file.empty()) {
      files.push_back(sc::resolve_path(s, file));
      // OGR's GML driver reads its schema from a .gfs beside the .gml: it decides what is read.
      fs::path gfs = fs::path(files.back()).replace_extension(".gfs");
      std::error_code ec;
      if (fs::path(file).extension() == ".gml" && fs::exists(gfs, ec)) files.push_back(gfs.string());
    }
    collect_files(s, n.children, files);
  }
}

std::string hex(std::uint64_t v) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(v));
  return text;
}

geometry::SeedResult seed_from_case(sim::io::CaseData&& data) {
  geometry::SeedResult seed;
  seed.particles = std::move(data.particles);
  seed.crs_wkt = data.crs_wkt;
  seed.origin = data.origin;
  if (data.terrain.nx > 0) {
    seed.ground.x0 = data.terrain.x0; seed.ground.y0 = data.terrain.y0; seed.ground.cell = data.terrain.cell;
    seed.ground.nx = data.terrain.nx; seed.ground.ny = data.terrain.ny; seed.ground.z = std::move(data.terrain.height);
  }
  seed.buildings = buildings_from_json(data.buildings_json);
  seed.gauges = gauges_from_json(data.gauges_json);
  seed.input_files = strings_from_json(data.inputs_json);
  const int dim = seed.particles.dimension;
  seed.bounds_min = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max(), 0};
  seed.bounds_max = {-seed.bounds_min.x, -seed.bounds_min.y, 0};
  if (dim == 3) { seed.bounds_min.z = seed.bounds_min.x; seed.bounds_max.z = seed.bounds_max.x; }
  for (const auto& x : seed.particles.position)
    for (int d = 0; d < dim; ++d) {
      seed.bounds_min[d] = std::min(seed.bounds_min[d], x[d]);
      seed.bounds_max[d] = std::max(seed.bounds_max[d], x[d]);
    }
  return seed;
}

// Debris nodes of the scene (sub-resolution bodies have no particles to count them by).
std::size_t count_debris(const std::vector<sc::SceneNode>& nodes) {
  std::size_t n = 0;
  for (const sc::SceneNode& node : nodes) n += (node.type == sc::NodeType::Debris) + count_debris(node.children);
  return n;
}

sim::io::CaseData case_from_seed(const geometry::SeedResult& seed, const sc::Scenario& s, const std::string& hash) {
  sim::io::CaseData data;
  data.particles = seed.particles;
  data.dx = s.dx;
  data.hash = hash;
  data.crs_wkt = seed.crs_wkt;
  data.origin = seed.origin;
  if (!seed.ground.empty()) {
    data.terrain.x0 = seed.ground.x0; data.terrain.y0 = seed.ground.y0; data.terrain.cell = seed.ground.cell;
    data.terrain.nx = seed.ground.nx; data.terrain.ny = seed.ground.ny; data.terrain.height = seed.ground.z;
  }
  data.buildings_json = buildings_to_json(seed.buildings);
  data.gauges_json = gauges_to_json(seed.gauges);
  data.inputs_json = strings_to_json(seed.input_files);
  return data;
}

// Steps per simulated second from the CFL limit with the free-fall speed of the deepest water.
double run_cost_estimate(const geometry::SeedResult& seed, const sc::Scenario& s) {
  const auto& p = seed.particles;
  const int up = s.dimension - 1;
  double top = -1e300, bottom = 1e300;
  std::size_t fluid = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == sim::Kind::Fluid) {
      top = std::max(top, p.position[i][up]);
      bottom = std::min(bottom, p.position[i][up]);
      ++fluid;
    }
  if (fluid == 0) return 0.0;
  double g = 0;
  for (int d = 0; d < s.dimension; ++d) g += s.gravity[d] * s.gravity[d];
  const double speed = std::sqrt(2.0 * std::sqrt(g) * (top - bottom + s.dx));
  const double dt = std::min(s.solver.dt_max, s.solver.cfl * s.solver.h_over_dx * s.dx / std::max(speed, 1e-9));
  return static_cast<double>(p.size()) * kSecondsPerParticleStep / dt;
}

}  // namespace

std::string case_hash(const sc::Scenario& scenario) {
  sc::Scenario geometry_only;
  geometry_only.name = "case";
  geometry_only.source_file = scenario.source_file;
  geometry_only.dimension = scenario.dimension;
  geometry_only.dx = scenario.dx;
  geometry_only.duration = 1.0;
  geometry_only.gravity = scenario.gravity;
  geometry_only.solver.h_over_dx = scenario.solver.h_over_dx;
  geometry_only.scene = scenario.scene;
  geometry_only.crs = scenario.crs;
  geometry_only.origin = scenario.origin;
  geometry_only.section = scenario.section;
  std::string bytes = sc::to_yaml(geometry_only);
  std::vector<std::string> files;
  collect_files(scenario, scenario.scene, files);
  for (const std::string& file : files) {
    bytes += "\nfile " + file + "\n";
    std::ifstream in(file, std::ios::binary);
    if (in) bytes.append(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  return hex(fnv1a_64(bytes));
}

PreparedCase prepare_case(const sc::Scenario& scenario, const fs::path& out_dir, const CaseBuildOptions& options) {
  auto log = options.log ? options.log : std::function<void(std::string)>([](std::string m) { spdlog::info(m); });
  PreparedCase prepared;
  CaseReport& report = prepared.report;
  report.case_path = out_dir / "case.h5";
  const std::string hash = case_hash(scenario);
  const auto t0 = std::chrono::steady_clock::now();
  if (!options.check_normals && sim::io::read_case_hash(report.case_path) == hash) {
    prepared.seed = seed_from_case(sim::io::read_case(report.case_path));
    prepared.seed.debris_bodies = count_debris(scenario.scene);
    report.reused = true;
  } else {
    geometry::SeedOptions seed_options;
    seed_options.force = options.force;
    seed_options.check_normals = options.check_normals;
    seed_options.warn = [&log](const std::string& m) { log("warning: " + m); };
    prepared.seed = geometry::seed_particles(scenario, seed_options);
    fs::create_directories(out_dir);
    sim::io::write_case(report.case_path, case_from_seed(prepared.seed, scenario, hash));
    if (options.preview) {
      report.preview_path = out_dir / "preview.png";
      write_kind_preview(prepared.seed.particles, scenario.dx, report.preview_path);
    }
  }
  report.build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const sim::Particles& p = prepared.seed.particles;
  for (sim::Kind k : p.kind) ++report.counts[static_cast<std::size_t>(k)];
  report.bounds_min = prepared.seed.bounds_min;
  report.bounds_max = prepared.seed.bounds_max;
  report.estimated = prepared.seed.estimated_particles;
  report.memory_estimate_bytes = static_cast<double>(p.size()) * kBytesPerParticle;
  report.seconds_per_simulated_second = run_cost_estimate(prepared.seed, scenario);
  report.particles_per_second = report.build_seconds > 0 ? static_cast<double>(p.size()) / report.build_seconds : 0;
  report.peak_rss_bytes = peak_rss_bytes();
  return prepared;
}

std::vector<std::string> describe_case(const PreparedCase& prepared) {
  const CaseReport& r = prepared.report;
  const auto& seed = prepared.seed;
  std::vector<std::string> lines;
  char text[512];
  const std::size_t total = seed.particles.size();
  std::snprintf(text, sizeof text, "%s %s: %zu particles (fluid %zu, wall %zu, dummy %zu, body %zu)%s",
                r.reused ? "reused" : "built", r.case_path.string().c_str(), total, r.counts[0], r.counts[1],
                r.counts[2], r.counts[3], r.estimated > 0 ? "" : "");
  lines.push_back(text);
  if (r.estimated > 0) {
    std::snprintf(text, sizeof text, "  estimate before seeding: %zu particles (%.0f%% of the count)", r.estimated,
                  100.0 * static_cast<double>(r.estimated) / std::max<double>(1.0, static_cast<double>(total)));
    lines.push_back(text);
  }
  const int dim = seed.particles.dimension;
  if (dim == 3) {
    std::snprintf(text, sizeof text, "  bounding box (local frame, m): x %.3f .. %.3f, y %.3f .. %.3f, z %.3f .. %.3f",
                  r.bounds_min.x, r.bounds_max.x, r.bounds_min.y, r.bounds_max.y, r.bounds_min.z, r.bounds_max.z);
  } else {
    std::snprintf(text, sizeof text, "  bounding box (m): x %.3f .. %.3f, y %.3f .. %.3f", r.bounds_min.x,
                  r.bounds_max.x, r.bounds_min.y, r.bounds_max.y);
  }
  lines.push_back(text);
  if (!seed.buildings.empty() || seed.debris_bodies > 0 || !seed.crs_wkt.empty()) {
    std::snprintf(text, sizeof text, "  buildings %zu, debris bodies %zu, gauges from nodes %zu, origin (%.3f, %.3f)",
                  seed.buildings.size(), seed.debris_bodies, seed.gauges.size(), seed.origin[0], seed.origin[1]);
    lines.push_back(text);
  }
  std::snprintf(text, sizeof text,
                "  run estimate: memory about %.2f GB; about %.3g s of wall time per simulated second on 2 cores "
                "(from the bench figures)",
                r.memory_estimate_bytes / 1e9, r.seconds_per_simulated_second);
  lines.push_back(text);
  std::snprintf(text, sizeof text, "  %s in %.2f s (%.3g particles/s), peak memory %.0f MB",
                r.reused ? "read" : "built", r.build_seconds, r.particles_per_second, r.peak_rss_bytes / 1e6);
  lines.push_back(text);
  if (!r.preview_path.empty()) lines.push_back("  preview: " + r.preview_path.string());
  const geometry::WallNormalCheck& nc = seed.normal_check;
  if (nc.done) {
    std::snprintf(text, sizeof text,
                  "  wall normals of the city's solids: %zu checked against the exact signed distance of their union: "
                  "%zu with dot(n, grad phi) < %.2f (%zu matched the gradient within dx/4 of an edge, %zu between the "
                  "gradients there), min %.3f, mean %.4f",
                  nc.checked, nc.below, nc.threshold, nc.near_kink, nc.medial, nc.min_dot, nc.mean_dot);
    lines.push_back(text);
  }
  return lines;
}

}  // namespace inundate::tools
