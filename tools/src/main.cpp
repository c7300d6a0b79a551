// The `inundate` command: `inundate run SCENARIO.yaml ...`, `inundate build ...`, `inundate batch ...`,
// `inundate bench ...`.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "inundate/scenarios/scenario_loader.hpp"
#include "inundate/tools/batch.hpp"
#include "inundate/tools/bench.hpp"
#include "inundate/tools/build_case.hpp"
#include "inundate/tools/products.hpp"
#include "inundate/tools/run_scenario.hpp"

#ifndef INUNDATE_VERSION
#define INUNDATE_VERSION "unknown"
#endif

namespace {

namespace fs = std::filesystem;
using namespace inundate;

struct RunArguments {
  std::string scenario;
  std::string out;
  std::vector<std::string> sets;
  bool resume = false;
  int threads = 0;
};

struct BatchArguments {
  std::string batch;
  std::string out;
  int jobs = 1;
  int threads_per_job = 0;
};

struct BuildArguments {
  std::string scenario;
  std::string out;
  std::vector<std::string> sets;
  bool force = false;
  bool check_normals = false;
};

void print_error(const std::string& message) { std::fprintf(stderr, "error: %s\n", message.c_str()); }

// Loads the scenario with its overrides; prints the error and returns false on bad input.
bool load(const std::string& file, const std::vector<std::string>& sets, scenarios::Scenario& scenario) {
  try {
    std::vector<scenarios::Override> overrides;
    for (const auto& text : sets) overrides.push_back(scenarios::parse_override(text));
    scenario = scenarios::load_scenario(file, overrides);
    return true;
  } catch (const scenarios::ScenarioError& e) {
    print_error(e.what());
    return false;
  }
}

int build_command(const BuildArguments& args) {
  scenarios::Scenario scenario;
  if (!load(args.scenario, args.sets, scenario)) return tools::kExitError;
  const fs::path out = args.out.empty() ? fs::path("out") / scenario.name : fs::path(args.out);
  tools::CaseBuildOptions options;
  options.force = args.force;
  options.check_normals = args.check_normals;
  options.log = [](std::string line) {
    if (line.rfind("warning: ", 0) == 0) spdlog::warn(line.substr(9)); else spdlog::info(line);
  };
  try {
    // A build always builds: an old case.h5 is replaced.
    std::error_code ec;
    fs::remove(out / "case.h5", ec);
    const tools::PreparedCase prepared = tools::prepare_case(scenario, out, options);
    for (const std::string& line : tools::describe_case(prepared)) std::printf("%s\n", line.c_str());
  } catch (const std::exception& e) {
    print_error(e.what());
    return tools::kExitError;
  }
  return 0;
}

int run_command(const RunArguments& args) {
  scenarios::Scenario scenario;
  if (!load(args.scenario, args.sets, scenario)) return tools::kExitError;
  tools::RunOptions options;
  options.out_dir = args.out.empty() ? fs::path("out") / scenario.name : fs::path(args.out);
  options.resume = args.resume;
  options.threads = args.threads;
  const tools::RunResult result = tools::run_scenario(scenario, options);
  if (result.exit_code == tools::kExitError) {
    print_error(result.message);
    if (result.summary.out_dir.empty()) return result.exit_code;
  }
  // Failures and interruptions were reported by the run itself; say where to look in every case.
  std::printf("outputs: %s\n", options.out_dir.string().c_str());
  return result.exit_code;
}

int products_command(const std::string& run_dir) {
  try {
    const tools::ProductInputs inputs = tools::read_product_inputs(run_dir);
    for (const fs::path& f : tools::write_products(run_dir, inputs)) std::printf("%s\n", f.string().c_str());
  } catch (const std::exception& e) {
    print_error(e.what());
    return tools::kExitError;
  }
  return 0;
}

int batch_command(const BatchArguments& args) {
  tools::BatchSpec spec;
  try {
    spec = tools::load_batch(args.batch);
  } catch (const tools::BatchError& e) {
    print_error(e.what());
    return tools::kExitError;
  }
  tools::BatchOptions options;
  options.out_dir = args.out.empty() ? fs::path("out") / fs::path(args.batch).stem() : fs::path(args.out);
  options.jobs = args.jobs;
  options.threads_per_job = args.threads_per_job;
  options.log = [](std::string line) {
    if (line.rfind("warning: ", 0) == 0) spdlog::warn(line.substr(9)); else spdlog::info(line);
  };
  const tools::BatchResult result = tools::run_batch(spec, options);
  if (result.exit_code == tools::kExitError) print_error(result.message);
  std::printf("outputs: %s (batch_summary.csv)\n", options.out_dir.string().c_str());
  return result.exit_code;
}

int run_main(int argc, char** argv) {
  CLI::App app{"inundate: urban tsunami inundation with incompressible SPH (ISPH)", "inundate"};
  app.set_version_flag("--version", "inundate " INUNDATE_VERSION, "print the version and exit");
  app.require_subcommand(1);

  RunArguments run_args;
  CLI::App* run = app.add_subcommand("run", "run a scenario");
  run->footer(
      "Outputs in DIR: run.h5 + run.xdmf (snapshots, open run.xdmf in ParaView), gauges.csv, checkpoint.h5,\n"
      "summary.json, scenario.resolved.yaml.\n"
      "Exit codes: 0 completed, 2 bad input or io error, 3 the simulation failed (failure_*.h5 written),\n"
      "130 interrupted by SIGINT/SIGTERM (continue with --resume).");
  run->add_option("scenario", run_args.scenario, "scenario file (YAML, see scenarios/FORMAT.md)")
      ->required()
      ->type_name("SCENARIO.yaml");
  run->add_option("--out", run_args.out, "output directory (default: out/<scenario name>)")->type_name("DIR");
  run->add_option("--set", run_args.sets, "override a value of the scenario, e.g. --set solver.cfl=0.1 (repeatable)")
      ->type_name("PATH=VALUE")
      ->allow_extra_args(false);
  run->add_flag("--resume", run_args.resume,
                "continue from DIR/checkpoint.h5 (same physics; the duration and outputs may change)");
  run->add_option("--threads", run_args.threads, "OpenMP threads (default: OMP_NUM_THREADS, else the usable CPUs: affinity capped by the cgroup quota)")
      ->check(CLI::NonNegativeNumber)
      ->type_name("N");

  BuildArguments build_args;
  CLI::App* build = app.add_subcommand("build", "turn a scenario's scene into particles (case.h5, preview.png)");
  build->footer(
      "Writes DIR/case.h5 (particles, kinds, normals, body ids, CRS, origin, ground grid, buildings) and\n"
      "DIR/preview.png; prints counts by kind, the bounding box and memory and run-time estimates.\n"
      "`inundate run` with the same DIR reuses the case while the scenario's geometry and input files are unchanged.");
  build->add_option("scenario", build_args.scenario, "scenario file (YAML, see scenarios/FORMAT.md)")
      ->required()
      ->type_name("SCENARIO.yaml");
  build->add_option("--out", build_args.out, "output directory (default: out/<scenario name>)")->type_name("DIR");
  build->add_option("--set", build_args.sets, "override a value of the scenario (repeatable)")
      ->type_name("PATH=VALUE")
      ->allow_extra_args(false);
  build->add_flag("--force", build_args.force, "build even when the particle estimate exceeds particle_limit");
  build->add_flag("--check-normals", build_args.check_normals,
                  "compare every wall normal of the city's solids with the gradient of an independent signed "
                  "distance field of their union (at dx/2) and print the result");

  std::string products_dir;
  CLI::App* products = app.add_subcommand("products", "write the inundation maps of a run again (from its last checkpoint)");
  products->footer(
      "Reads RUN_DIR/case.h5 and the maps in RUN_DIR/checkpoint.h5 (a finished or interrupted run) and writes\n"
      "3D: depth_max, arrival_time, speed_max, momentum_flux_max, duration (.tif and .png), exposure.csv and\n"
      "exposure.geojson (with buildings); 2D: profiles.csv. Prints the files written.");
  products->add_option("run_dir", products_dir, "the output directory of `inundate run`")->required()->type_name("RUN_DIR");

  BatchArguments batch_args;
  CLI::App* batch = app.add_subcommand("batch", "run a sweep of a scenario's values (see scenarios/BATCH_FORMAT.md)");
  batch->footer(
      "Outputs in DIR: a folder per case (the outputs of `inundate run` and case.json), batch_summary.csv\n"
      "(a row per case), ensemble/ (depth_max_max.tif, depth_max_mean.tif, exceed_<level>m.tif) when the cases\n"
      "write depth_max.tif. Run the same command again to continue: completed cases are skipped, interrupted\n"
      "ones resumed from their checkpoint.\n"
      "Exit codes: 0 every case completed, 2 bad batch file (nothing runs) or io error, 3 some case did not\n"
      "complete, 130 interrupted by SIGINT/SIGTERM.");
  batch->add_option("batch", batch_args.batch, "batch file (YAML, see scenarios/BATCH_FORMAT.md)")
      ->required()
      ->type_name("BATCH.yaml");
  batch->add_option("--out", batch_args.out, "output directory (default: out/<batch file name without .yaml>)")
      ->type_name("DIR");
  batch->add_option("--jobs", batch_args.jobs, "cases run at the same time (default: 1)")
      ->check(CLI::PositiveNumber)
      ->type_name("N");
  batch->add_option("--threads-per-job", batch_args.threads_per_job,
                    "OpenMP threads of each case (default: usable CPUs / jobs, at least 1)")
      ->check(CLI::NonNegativeNumber)
      ->type_name("M");

  tools::BenchOptions bench_args;
  CLI::App* bench = app.add_subcommand("bench", "time solver steps on generated cases");
  bench->add_option("--particles", bench_args.particles, "particle counts (default: 100000 1000000)")
      ->check(CLI::PositiveNumber)
      ->type_name("N ...");
  bench->add_option("--steps", bench_args.steps, "timed steps per case after the first (default: 5)")
      ->check(CLI::PositiveNumber)
      ->type_name("K");
  bench->add_option("--threads", bench_args.threads, "OpenMP threads (default: OMP_NUM_THREADS, else the usable CPUs: affinity capped by the cgroup quota)")
      ->check(CLI::NonNegativeNumber)
      ->type_name("N");
  bench->add_option("--pressure-solver", bench_args.pressure_solver,
                    "cg-two-level (default, as runs use), cg (Jacobi), bicgstab or bicgstab-ilut")
      ->check(CLI::IsMember({"cg", "bicgstab", "bicgstab-ilut", "cg-two-level"}));

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);  // --help, --version
    print_error(e.what());
    std::fprintf(stderr, "run 'inundate --help' for usage\n");
    return 2;
  }

  auto logger = spdlog::stderr_color_mt("inundate");
  logger->set_pattern("[%T] %^%l%$: %v");
  spdlog::set_default_logger(logger);

  if (run->parsed()) return run_command(run_args);
  if (build->parsed()) return build_command(build_args);
  if (batch->parsed()) return batch_command(batch_args);
  if (bench->parsed()) return tools::run_bench(bench_args);
  if (products->parsed()) return products_command(products_dir);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run_main(argc, argv);
  } catch (const std::exception& e) {
    print_error(e.what());
  } catch (...) {
    print_error("unknown error");
  }
  return 1;
}
