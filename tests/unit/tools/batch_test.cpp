// `inundate batch`: batch files (expansion, names, errors), run_batch() (each case once, skipping,
// resuming after an interruption, failing cases), batch_summary.csv and the ensemble GeoTIFF math.
#include <gdal_priv.h>
#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>

#include "inundate/simulation/io/checkpoint.hpp"
#include "inundate/tools/batch.hpp"
#include "inundate/tools/interrupt.hpp"
#include "tools_test_support.hpp"

namespace inundate::tools {
namespace {

namespace fs = std::filesystem;
using testing::read_text;
using testing::TempDir;

const std::string kTiny = std::string(INUNDATE_TEST_DATA) + "/cli/tiny_dam_break.yaml";

BatchSpec parse(const std::string& text) { return parse_batch(text, "b.yaml", "/base"); }

std::string parse_error(const std::string& text) {
  try {
    parse(text);
  } catch (const BatchError& e) {
    return e.what();
  }
  return "(no error)";
}

fs::path write(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  for (std::string line; std::getline(s, line);) out.push_back(line);
  return out;
}

// --- batch files ---------------------------------------------------------------------------------------

TEST(BatchFile, ProductVariesTheFirstParameterSlowestAndNamesCasesByValue) {
  const BatchSpec spec = parse(R"(scenario: dam.yaml
set: {duration: 0.02}
sweep:
  mode: product
  parameters:
    scene.column.max.1: [0.3, 0.4]
    solver.cfl: {from: 0.1, to: 0.3, step: 0.1}
)");
  EXPECT_EQ(spec.scenario_file, fs::path("/base/dam.yaml"));
  EXPECT_EQ(spec.mode, "product");
  ASSERT_EQ(spec.parameters, (std::vector<std::string>{"scene.column.max.1", "solver.cfl"}));
  ASSERT_EQ(spec.cases.size(), 6u);
  EXPECT_EQ(spec.cases[0].name, "max.1-0.3_cfl-0.1");
  EXPECT_EQ(spec.cases[2].name, "max.1-0.3_cfl-0.3");  // %.12g: not 0.30000000000000004
  EXPECT_EQ(spec.cases[3].name, "max.1-0.4_cfl-0.1");
  ASSERT_EQ(spec.cases[4].overrides.size(), 3u);
  EXPECT_EQ(spec.cases[4].overrides[0].path, "duration");
  EXPECT_EQ(spec.cases[4].overrides[1].value, "0.4");
  EXPECT_EQ(spec.cases[4].overrides[2].value, "0.2");
  EXPECT_EQ(spec.exceedance_levels, (std::vector<double>{0.5, 2.0}));
}

TEST(BatchFile, ZipPairsTheListsAndLabelsAreUniqueSuffixes) {
  const BatchSpec spec = parse(R"(scenario: /abs/dam.yaml
sweep:
  mode: zip
  parameters:
    scene.a.max.1: [1, 2]
    scene.b.max.1: [3, 4]
ensemble: {exceedance: [0.1, 1]}
)");
  EXPECT_EQ(spec.scenario_file, fs::path("/abs/dam.yaml"));
  ASSERT_EQ(spec.cases.size(), 2u);
  EXPECT_EQ(spec.cases[1].name, "a.max.1-2_b.max.1-4");
  EXPECT_EQ(spec.exceedance_levels, (std::vector<double>{0.1, 1.0}));
  EXPECT_EQ(exceedance_file_name(0.1), "exceed_0.1m.tif");
  EXPECT_EQ(exceedance_file_name(2.0), "exceed_2m.tif");
}

TEST(BatchFile, CasesModeKeepsNamesAndFillsMissingValuesWithBlanks) {
  const BatchSpec spec = parse(R"(scenario: dam.yaml
sweep:
  cases:
    - {name: low, set: {scene.column.max.1: 0.3}}
    - {set: {solver.cfl: 0.1, scene.column.max.1: "0.4 m/s"}}
    - {}
)");
  EXPECT_EQ(spec.mode, "cases");
  ASSERT_EQ(spec.parameters, (std::vector<std::string>{"scene.column.max.1", "solver.cfl"}));
  ASSERT_EQ(spec.cases.size(), 3u);
  EXPECT_EQ(spec.cases[0].name, "low");
  EXPECT_EQ(spec.cases[0].values, (std::vector<std::string>{"0.3", ""}));
  EXPECT_EQ(spec.cases[1].name, "max.1-0.4-m-s_cfl-0.1");  // filesystem-safe
  EXPECT_EQ(spec.cases[2].name, "case-3");
}

TEST(BatchFile, EqualDerivedNamesAreMadeUnique) {
  const BatchSpec spec = parse("scenario: d.yaml\nsweep: {parameters: {name: [a/b, a_b, a b]}}\n");
  ASSERT_EQ(spec.cases.size(), 3u);
  EXPECT_EQ(spec.cases[0].name, "name-a-b");
  EXPECT_EQ(spec.cases[1].name, "name-a-b-2");
  EXPECT_EQ(spec.cases[2].name, "name-a-b-3");
}

TEST(BatchFile, ErrorsNameTheFileLineAndKey) {
  EXPECT_EQ(parse_error("scenario: d.yaml\nsweep: {parameters: {dx: [1]}}\nsweeps: 1\n"),
            "b.yaml:3:1: sweeps: unknown key; allowed: ensemble, scenario, set, sweep");
  EXPECT_EQ(parse_error("scenario: d.yaml\nsweep:\n  mode: zip\n  parameters:\n    dx: [1, 2]\n    solver.cfl: [1]\n"),
            "b.yaml:6:17: sweep.parameters.solver.cfl: 1 values, but dx has 2 (mode zip pairs the lists up)");
  EXPECT_EQ(parse_error("scenario: d.yaml\nsweep: {mode: grid, parameters: {dx: [1]}}\n"),
            "b.yaml:2:15: sweep.mode: 'grid' is not one of product, zip, cases");
  EXPECT_EQ(parse_error("sweep: {parameters: {dx: [1]}}\n"),
            "b.yaml:1:1: scenario: required (the base scenario file, relative to the batch file)");
  EXPECT_NE(parse_error("scenario: d.yaml\nsweep: {parameters: {dx: {from: 1, to: 0, step: 1}}}\n")
                .find("sweep.parameters.dx.to: must be >= from"),
            std::string::npos);
  EXPECT_NE(parse_error("scenario: d.yaml\nsweep: {cases: [{name: ../x}]}\n").find("is not a folder name"),
            std::string::npos);
  EXPECT_NE(parse_error("scenario: d.yaml\nsweep: {cases: [{name: a}, {name: a}]}\n").find("used by two cases"),
            std::string::npos);
  EXPECT_NE(parse_error("scenario: d.yaml\nset: {dx: 1}\nsweep: {parameters: {dx: [1]}}\n").find("also in set"),
            std::string::npos);
  EXPECT_NE(parse_error("scenario: d.yaml\nsweep: {parameters: {dx: [[1, 2]]}}\n").find("must be a single value"),
            std::string::npos);
  EXPECT_NE(parse_error("scenario: d.yaml\nsweep: {parameters: {dx: [1]}, cases: []}\n").find("only with mode cases"),
            std::string::npos);
}

TEST(BatchFile, PathsTheBaseScenarioRejectsAreReportedBeforeAnythingRuns) {
  TempDir dir;
  const fs::path file = write(dir / "b.yaml", "scenario: " + kTiny + "\nsweep:\n  parameters:\n"
                                              "    solver.cfl: [0.1, 0.2]\n    solver.cflx: [1]\n");
  try {
    load_batch(file);
    FAIL() << "no error";
  } catch (const BatchError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(file.string() + ":5:5: case cfl-0.1_cflx-1: ", 0), 0u) << what;
    EXPECT_NE(what.find("solver.cflx"), std::string::npos) << what;
    EXPECT_NE(what.find("(2 of 2 cases rejected by the base scenario; nothing was run)"), std::string::npos) << what;
  }
  EXPECT_FALSE(fs::exists(dir / "out"));
  // A value out of range, too.
  write(file, "scenario: " + kTiny + "\nsweep: {parameters: {solver.cfl: [0.5, 7]}}\n");
  EXPECT_THROW(load_batch(file), BatchError);
  write(file, "scenario: missing.yaml\nsweep: {parameters: {solver.cfl: [0.5]}}\n");
  EXPECT_THROW(load_batch(file), BatchError);
}

TEST(BatchFile, TheBundledDamBreakBatchLoads) {
  const BatchSpec spec = load_batch(fs::path(INUNDATE_SOURCE_DIR) / "scenarios/dam_break_2d/batch.yaml");
  ASSERT_EQ(spec.cases.size(), 4u);
  EXPECT_EQ(spec.cases[0].name, "max.1-0.15_cfl-0.1");
  EXPECT_EQ(spec.cases[3].scenario.duration, 0.05);
  EXPECT_EQ(spec.cases[3].scenario.solver.cfl, 0.2);
}

TEST(BatchFile, TheBundledYokosukaBatchLoads) {
  const BatchSpec spec = load_batch(fs::path(INUNDATE_SOURCE_DIR) / "scenarios/yokosuka/batch.yaml");
  ASSERT_EQ(spec.cases.size(), 6u);  // three bore heights × two tide levels
  EXPECT_EQ(spec.cases[0].scenario.dx, 2.0);
  EXPECT_EQ(spec.cases[5].scenario.duration, 2.0);
  EXPECT_EQ(spec.cases[5].scenario.scene.size(), spec.cases[0].scenario.scene.size());
  EXPECT_FALSE(spec.cases[5].scenario.outputs.surface_meshes);
}

TEST(Interrupt, InnerGuardsShareTheOuterRequest) {
  InterruptGuard outer;
  request_interrupt();
  {
    InterruptGuard inner;  // a run inside a batch: does not clear the batch's request
    EXPECT_TRUE(interrupt_requested());
  }
  EXPECT_TRUE(interrupt_requested());
  clear_interrupt();
}

// --- running batches ------------------------------------------------------------------------------------

// Quiet options; log lines kept.
struct Log {
  std::mutex mutex;
  std::vector<std::string> lines;
};
BatchOptions options(const fs::path& out, Log* log, int jobs = 2) {
  BatchOptions o;
  o.out_dir = out;
  o.jobs = jobs;
  o.threads_per_job = 1;  // bitwise comparable between batches
  o.log = [log](std::string line) {
    if (!log) return;
    const std::lock_guard<std::mutex> lock(log->mutex);
    log->lines.push_back(std::move(line));
  };
  return o;
}

// Four short cases of the tiny dam break (0.02 s each).
BatchSpec four_cases(const TempDir& dir, const std::string& extra = "") {
  return load_batch(write(dir / "b.yaml", "scenario: " + kTiny + "\nset: {duration: 0.02}\nsweep:\n  parameters:\n"
                                          "    scene.tank.column.max.1: [0.3, 0.4]\n    solver.cfl: [0.2, 0.3]\n" + extra));
}

TEST(Batch, RunsEveryCaseOnceWritesTheSummaryAndSkipsThemNextTime) {
  TempDir dir;
  const BatchSpec spec = four_cases(dir);
  Log log;
  const BatchResult first = run_batch(spec, options(dir / "out", &log));
  ASSERT_EQ(first.exit_code, 0) << first.message;
  ASSERT_EQ(first.cases.size(), 4u);
  for (const CaseOutcome& c : first.cases) {
    EXPECT_EQ(c.session, "ran") << c.name;
    EXPECT_EQ(c.status, "completed") << c.name;
    EXPECT_GT(c.steps, 0);
    const auto summary = nlohmann::json::parse(read_text(dir / "out" / c.name / "summary.json"));
    EXPECT_EQ(summary["status"], "completed");
    EXPECT_EQ(summary["simulated_time"], 0.02);
    EXPECT_EQ(summary["threads"], 1);
    const auto case_json = nlohmann::json::parse(read_text(dir / "out" / c.name / "case.json"));
    EXPECT_EQ(case_json["name"], c.name);
    EXPECT_EQ(case_json["overrides"].size(), 3u);
  }
  EXPECT_EQ(first.cases[1].name, "max.1-0.3_cfl-0.3");
  const auto csv1 = lines(read_text(dir / "out" / "batch_summary.csv"));
  ASSERT_EQ(csv1.size(), 5u);
  EXPECT_EQ(csv1[0],
            "name,scene.tank.column.max.1,solver.cfl,status,exit_code,wall_time_s,steps,simulated_time_s,depth_max_max_m,"
            "depth_max_mean_m,wet_cells,session,message");
  EXPECT_EQ(csv1[2].rfind("max.1-0.3_cfl-0.3,0.3,0.3,completed,0,", 0), 0u) << csv1[2];
  EXPECT_NE(csv1[2].find(",0.02,,,,ran,"), std::string::npos) << csv1[2];  // no depth_max.tif: empty fields

  const auto gauges_before = read_text(dir / "out" / first.cases[3].name / "gauges.csv");
  const BatchResult second = run_batch(spec, options(dir / "out", &log));
  ASSERT_EQ(second.exit_code, 0) << second.message;
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(second.cases[i].session, "skipped") << second.cases[i].name;
    EXPECT_EQ(second.cases[i].steps, first.cases[i].steps);
  }
  EXPECT_EQ(read_text(dir / "out" / first.cases[3].name / "gauges.csv"), gauges_before);
}

TEST(Batch, InterruptedThenRerunGivesTheUninterruptedResults) {
  TempDir dir;
  const BatchSpec spec = four_cases(dir);
  const BatchResult straight = run_batch(spec, options(dir / "straight", nullptr, 1));
  ASSERT_EQ(straight.exit_code, 0) << straight.message;

  // One job: stop in the second case, at its first progress line.
  auto stop = options(dir / "stopped", nullptr, 1);
  bool raised = false;
  stop.log = [&](std::string line) {
    if (!raised && line.rfind(spec.cases[1].name + ": t=", 0) == 0) {
      raised = true;
      std::raise(SIGINT);
    }
  };
  const BatchResult stopped = run_batch(spec, stop);
  ASSERT_TRUE(raised);
  ASSERT_EQ(stopped.exit_code, 130) << stopped.message;
  EXPECT_EQ(stopped.cases[0].status, "completed");
  EXPECT_EQ(stopped.cases[1].status, "interrupted");
  EXPECT_EQ(stopped.cases[2].session, "not run");
  EXPECT_EQ(stopped.cases[3].session, "not run");
  EXPECT_NE(read_text(dir / "stopped" / "batch_summary.csv").find(",interrupted,130,"), std::string::npos);

  const BatchResult rerun = run_batch(spec, options(dir / "stopped", nullptr, 2));
  ASSERT_EQ(rerun.exit_code, 0) << rerun.message;
  EXPECT_EQ(rerun.cases[0].session, "skipped");
  EXPECT_EQ(rerun.cases[1].session, "resumed");
  EXPECT_EQ(rerun.cases[2].session, "ran");
  EXPECT_EQ(rerun.cases[3].session, "ran");
  for (std::size_t i = 0; i < 4; ++i) {
    const fs::path a = dir / "straight" / spec.cases[i].name, b = dir / "stopped" / spec.cases[i].name;
    EXPECT_EQ(read_text(a / "gauges.csv"), read_text(b / "gauges.csv")) << spec.cases[i].name;
    EXPECT_EQ(read_text(a / "steps.csv"), read_text(b / "steps.csv")) << spec.cases[i].name;
    const auto x = sim::io::read_checkpoint(a / "checkpoint.h5");
    const auto y = sim::io::read_checkpoint(b / "checkpoint.h5");
    EXPECT_EQ(x.state.step, y.state.step);
    EXPECT_TRUE(testing::same_bytes(x.particles.position, y.particles.position)) << spec.cases[i].name;
    EXPECT_TRUE(testing::same_bytes(x.particles.velocity, y.particles.velocity)) << spec.cases[i].name;
    EXPECT_EQ(rerun.cases[i].steps, straight.cases[i].steps);
  }
}

TEST(Batch, AFailingCaseIsRecordedAndTheOthersComplete) {
  TempDir dir;
  // One PPE iteration to a 1e-14 tolerance cannot converge: a SimulationFailure at the first step.
  const BatchSpec spec = load_batch(write(dir / "b.yaml", "scenario: " + kTiny + R"(
set: {duration: 0.01}
sweep:
  cases:
    - {name: fine}
    - {name: broken, set: {solver.ppe_max_iterations: 1, solver.ppe_tolerance: 1e-14}}
    - {name: also_fine, set: {solver.cfl: 0.3}}
)"));
  const BatchResult result = run_batch(spec, options(dir / "out", nullptr, 2));
  EXPECT_EQ(result.exit_code, kBatchSomeCasesFailed);
  EXPECT_NE(result.message.find("1 of 3 cases did not complete"), std::string::npos) << result.message;
  EXPECT_EQ(result.cases[0].status, "completed");
  EXPECT_EQ(result.cases[1].status, "failed");
  EXPECT_EQ(result.cases[1].exit_code, kExitFailed);
  EXPECT_NE(result.cases[1].message.find("did not converge"), std::string::npos) << result.cases[1].message;
  EXPECT_EQ(result.cases[2].status, "completed");
  const std::string csv = read_text(dir / "out" / "batch_summary.csv");
  EXPECT_NE(csv.find("broken,1,1e-14,,failed,3,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("pressure Poisson equation did not converge"), std::string::npos) << csv;
}

// --- GeoTIFF --------------------------------------------------------------------------------------------

constexpr float kNo = -9999.0f;

void write_tif(const fs::path& file, int w, int h, const std::vector<float>& v, double x0 = 1000.0) {
  GDALAllRegister();
  GDALDataset* d = GetGDALDriverManager()->GetDriverByName("GTiff")->Create(file.c_str(), w, h, 1, GDT_Float32, nullptr);
  ASSERT_NE(d, nullptr);
  double t[6] = {x0, 2.0, 0.0, 5000.0, 0.0, -2.0};
  d->SetGeoTransform(t);
  OGRSpatialReference srs;
  srs.importFromEPSG(6677);
  char* wkt = nullptr;
  srs.exportToWkt(&wkt);
  d->SetProjection(wkt);
  CPLFree(wkt);
  d->GetRasterBand(1)->SetNoDataValue(kNo);
  ASSERT_EQ(d->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, w, h, const_cast<float*>(v.data()), w, h, GDT_Float32, 0, 0),
            CE_None);
  GDALClose(d);
}

std::vector<float> read_tif(const fs::path& file, double* transform = nullptr, double* nodata = nullptr) {
  GDALDataset* d = static_cast<GDALDataset*>(GDALOpen(file.c_str(), GA_ReadOnly));
  EXPECT_NE(d, nullptr) << file;
  if (!d) return {};
  const int w = d->GetRasterXSize(), h = d->GetRasterYSize();
  std::vector<float> v(static_cast<std::size_t>(w * h));
  EXPECT_EQ(d->GetRasterBand(1)->RasterIO(GF_Read, 0, 0, w, h, v.data(), w, h, GDT_Float32, 0, 0), CE_None);
  if (transform) d->GetGeoTransform(transform);
  if (nodata) *nodata = d->GetRasterBand(1)->GetNoDataValue();
  OGRSpatialReference srs(d->GetProjectionRef());
  EXPECT_STREQ(srs.GetAuthorityCode(nullptr), "6677");
  EXPECT_STREQ(d->GetMetadataItem("ENSEMBLE_MEMBERS"), "3");
  GDALClose(d);
  return v;
}

TEST(Ensemble, MaxMeanAndExceedanceOverTheCases) {
  TempDir dir;
  // 4 x 1 cells: never wet anywhere; wet in one case; wet in all; 2.5 m / 1 m / nodata.
  write_tif(dir / "a.tif", 4, 1, {kNo, 0.2f, 1.0f, 2.5f});
  write_tif(dir / "b.tif", 4, 1, {kNo, kNo, 3.0f, 1.0f});
  write_tif(dir / "c.tif", 4, 1, {kNo, kNo, 0.5f, kNo});

  const auto stats = depth_max_stats(dir / "a.tif");
  ASSERT_TRUE(stats);
  EXPECT_FLOAT_EQ(stats->max, 2.5);
  EXPECT_NEAR(stats->mean, (0.2 + 1.0 + 2.5) / 3.0, 1e-7);
  EXPECT_EQ(stats->wet_cells, 3);
  EXPECT_FALSE(depth_max_stats(dir / "none.tif"));

  const auto files = write_ensemble({dir / "a.tif", dir / "b.tif", dir / "c.tif"}, dir / "ensemble", {0.5, 2.0});
  ASSERT_EQ(files.size(), 4u);
  double t[6] = {}, nodata = 0.0;
  const auto max = read_tif(dir / "ensemble" / "depth_max_max.tif", t, &nodata);
  EXPECT_EQ(nodata, -9999.0);
  EXPECT_EQ(t[0], 1000.0);
  EXPECT_EQ(t[1], 2.0);
  EXPECT_EQ(t[3], 5000.0);
  EXPECT_EQ(t[5], -2.0);
  EXPECT_EQ(max, (std::vector<float>{kNo, 0.2f, 3.0f, 2.5f}));
  const auto mean = read_tif(dir / "ensemble" / "depth_max_mean.tif");
  ASSERT_EQ(mean.size(), 4u);
  EXPECT_EQ(mean[0], kNo);
  EXPECT_FLOAT_EQ(mean[1], 0.2f / 3.0f);  // never wet in two cases: 0 there
  EXPECT_FLOAT_EQ(mean[2], 4.5f / 3.0f);
  EXPECT_FLOAT_EQ(mean[3], 3.5f / 3.0f);
  const auto half = read_tif(dir / "ensemble" / "exceed_0.5m.tif");
  ASSERT_EQ(half.size(), 4u);
  EXPECT_EQ(half[0], kNo);
  EXPECT_EQ(half[1], 0.0f);
  EXPECT_FLOAT_EQ(half[2], 2.0f / 3.0f);  // 0.5 does not exceed 0.5
  EXPECT_FLOAT_EQ(half[3], 2.0f / 3.0f);
  const auto two = read_tif(dir / "ensemble" / "exceed_2m.tif");
  ASSERT_EQ(two.size(), 4u);
  EXPECT_FLOAT_EQ(two[2], 1.0f / 3.0f);
  EXPECT_FLOAT_EQ(two[3], 1.0f / 3.0f);
}

TEST(Ensemble, GridsThatDifferAreAnError) {
  TempDir dir;
  write_tif(dir / "a.tif", 2, 1, {1.0f, 2.0f});
  write_tif(dir / "b.tif", 2, 1, {1.0f, 2.0f}, 1010.0);
  write_tif(dir / "c.tif", 3, 1, {1.0f, 2.0f, 3.0f});
  try {
    write_ensemble({dir / "a.tif", dir / "b.tif"}, dir / "e", {0.5});
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("the geotransforms differ"), std::string::npos) << e.what();
  }
  try {
    write_ensemble({dir / "a.tif", dir / "c.tif"}, dir / "e", {0.5});
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("the grids differ (3 x 1 cells against 2 x 1)"), std::string::npos) << e.what();
  }
}

// A batch whose cases have depth_max.tif (written here after a first batch, as the run's products will):
// the summary's statistics and the ensemble folder.
TEST(Batch, CasesWithDepthMaxGiveStatisticsAndEnsembleProducts) {
  TempDir dir;
  const BatchSpec spec = load_batch(write(dir / "b.yaml", "scenario: " + kTiny +
                                                              "\nset: {duration: 0.01}\nsweep: {parameters: {solver.cfl: [0.2, 0.3, 0.4]}}\n"));
  ASSERT_EQ(run_batch(spec, options(dir / "out", nullptr)).exit_code, 0);
  write_tif(dir / "out" / spec.cases[0].name / "depth_max.tif", 2, 1, {1.0f, kNo});
  write_tif(dir / "out" / spec.cases[1].name / "depth_max.tif", 2, 1, {3.0f, 0.0f});
  write_tif(dir / "out" / spec.cases[2].name / "depth_max.tif", 2, 1, {0.25f, 0.75f});
  const BatchResult again = run_batch(spec, options(dir / "out", nullptr));
  ASSERT_EQ(again.exit_code, 0) << again.message;
  ASSERT_EQ(again.ensemble_files.size(), 4u);
  ASSERT_TRUE(again.cases[1].depth);
  EXPECT_EQ(again.cases[1].depth->max, 3.0);
  EXPECT_EQ(again.cases[1].depth->mean, 1.5);
  EXPECT_EQ(again.cases[1].depth->wet_cells, 1);
  const std::string csv = read_text(dir / "out" / "batch_summary.csv");
  EXPECT_NE(csv.find(",3,1.5,1,skipped,"), std::string::npos) << csv;
  EXPECT_EQ(read_tif(dir / "out" / "ensemble" / "depth_max_max.tif"), (std::vector<float>{3.0f, 0.75f}));
}

}  // namespace
}  // namespace inundate::tools
