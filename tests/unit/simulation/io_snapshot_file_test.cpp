// run.h5 + run.xdmf: layout, resume (keep_count), sidecar contents.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <charconv>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "inundate/simulation/io/snapshot_file.hpp"

#include "io_test_support.hpp"

namespace fs = std::filesystem;
using namespace inundate::sim;

namespace {

using inundate::sim::testing::TempDir;

Particles sample(std::size_t n, int dimension, double shift) {
  Particles p;
  p.dimension = dimension;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = static_cast<double>(i) * 0.1 + shift;
    p.add({x, 2.0 * x, dimension == 3 ? -x : 0.0}, static_cast<Kind>(i % kKindCount));
    p.velocity[i] = {shift, -x, 0.0};
    p.pressure[i] = 1000.0 * x;
    p.id[i] = static_cast<std::int64_t>(100 + i);
  }
  return p;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

// Values of every `key="..."` in `text`, in order.
std::vector<std::string> values_of(const std::string& text, const std::string& key) {
  std::vector<std::string> out;
  const std::string marker = key + "=\"";
  for (auto at = text.find(marker); at != std::string::npos; at = text.find(marker, at + 1)) {
    const auto begin = at + marker.size();
    out.push_back(text.substr(begin, text.find('"', begin) - begin));
  }
  return out;
}

// Minimal XML check: every element is closed in order and the root is Xdmf.
bool tags_balanced(const std::string& xml) {
  std::vector<std::string> stack;
  bool saw_root = false;
  for (auto at = xml.find('<'); at != std::string::npos; at = xml.find('<', at + 1)) {
    const auto end = xml.find('>', at);
    if (end == std::string::npos) return false;
    const std::string tag = xml.substr(at + 1, end - at - 1);
    if (tag.empty() || tag[0] == '?' || tag[0] == '!') continue;
    if (tag[0] == '/') {
      if (stack.empty() || stack.back() != tag.substr(1)) return false;
      stack.pop_back();
      continue;
    }
    const std::string name = tag.substr(0, tag.find_first_of(" \t\n/"));
    if (stack.empty()) {
      if (saw_root || name != "Xdmf") return false;
      saw_root = true;
    }
    if (tag.back() != '/') stack.push_back(name);
  }
  return saw_root && stack.empty();
}

std::string string_attribute(hid_t obj, const char* name) {
  const hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
  const hid_t t = H5Aget_type(a);
  EXPECT_EQ(H5Tget_class(t), H5T_STRING);
  std::string s(H5Tget_size(t), '\0');
  H5Aread(a, t, s.data());
  H5Tclose(t);
  H5Aclose(a);
  return s.substr(0, s.find('\0'));
}

template <class T>
T attribute(hid_t obj, const char* name, hid_t mem_type) {
  T value{};
  const hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
  EXPECT_GE(a, 0) << name;
  H5Aread(a, mem_type, &value);
  H5Aclose(a);
  return value;
}

struct DatasetInfo {
  H5T_class_t cls = H5T_NO_CLASS;
  std::size_t size = 0;
  H5T_sign_t sign = H5T_SGN_ERROR;
  std::vector<hsize_t> dims;
};

DatasetInfo info(hid_t loc, const std::string& path) {
  DatasetInfo out;
  const hid_t d = H5Dopen2(loc, path.c_str(), H5P_DEFAULT);
  EXPECT_GE(d, 0) << path;
  if (d < 0) return out;
  const hid_t t = H5Dget_type(d);
  const hid_t s = H5Dget_space(d);
  out.cls = H5Tget_class(t);
  out.size = H5Tget_size(t);
  if (out.cls == H5T_INTEGER) out.sign = H5Tget_sign(t);
  out.dims.resize(static_cast<std::size_t>(H5Sget_simple_extent_ndims(s)));
  H5Sget_simple_extent_dims(s, out.dims.data(), nullptr);
  H5Sclose(s);
  H5Tclose(t);
  H5Dclose(d);
  return out;
}

std::vector<std::string> snapshot_groups(const fs::path& file) {
  std::vector<std::string> names;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_GE(f, 0);
  const hid_t g = H5Gopen2(f, "/snapshots", H5P_DEFAULT);
  hsize_t n = 0;
  H5Gget_num_objs(g, &n);
  for (hsize_t i = 0; i < n; ++i) {
    char name[64] = {};
    H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, i, name, sizeof name, H5P_DEFAULT);
    names.emplace_back(name);
  }
  H5Gclose(g);
  H5Fclose(f);
  return names;
}

template <class F>
void expect_error(F f, std::initializer_list<std::string> parts) {
  try {
    f();
    ADD_FAILURE() << "no exception thrown";
  } catch (const std::runtime_error& e) {
    for (const std::string& part : parts) EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(IoSnapshotFile, WritesTheDocumentedLayout) {
  TempDir dir;
  const fs::path h5 = dir.path / "run.h5";
  const std::vector<std::size_t> sizes = {5, 7, 6};
  {
    io::SnapshotFile file(h5, 0);
    for (std::size_t k = 0; k < sizes.size(); ++k)
      file.write(sample(sizes[k], 2, static_cast<double>(k)), 0.5 * static_cast<double>(k),
                 static_cast<std::int64_t>(k));
    ASSERT_EQ(file.snapshots().size(), 3u);
    EXPECT_EQ(file.xdmf_path(), dir.path / "run.xdmf");
  }
  EXPECT_EQ(snapshot_groups(h5), (std::vector<std::string>{"000000", "000001", "000002"}));

  const hid_t f = H5Fopen(h5.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  EXPECT_EQ(string_attribute(f, "format"), "inundate-run-1");
  EXPECT_EQ(attribute<int>(f, "dimension", H5T_NATIVE_INT), 2);
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    const std::string g = "/snapshots/00000" + std::to_string(k);
    const hsize_t n = sizes[k];
    const hid_t group = H5Gopen2(f, g.c_str(), H5P_DEFAULT);
    EXPECT_EQ(attribute<double>(group, "time", H5T_NATIVE_DOUBLE), 0.5 * static_cast<double>(k));
    H5Gclose(group);

    DatasetInfo d = info(f, g + "/position");
    EXPECT_EQ(d.cls, H5T_FLOAT);
    EXPECT_EQ(d.size, 8u);
    EXPECT_EQ(d.dims, (std::vector<hsize_t>{n, 3}));
    d = info(f, g + "/velocity");
    EXPECT_EQ(d.cls, H5T_FLOAT);
    EXPECT_EQ(d.size, 8u);
    EXPECT_EQ(d.dims, (std::vector<hsize_t>{n, 3}));
    d = info(f, g + "/pressure");
    EXPECT_EQ(d.cls, H5T_FLOAT);
    EXPECT_EQ(d.size, 8u);
    EXPECT_EQ(d.dims, (std::vector<hsize_t>{n}));
    d = info(f, g + "/kind");
    EXPECT_EQ(d.cls, H5T_INTEGER);
    EXPECT_EQ(d.size, 1u);
    EXPECT_EQ(d.sign, H5T_SGN_NONE);
    EXPECT_EQ(d.dims, (std::vector<hsize_t>{n}));
    d = info(f, g + "/id");
    EXPECT_EQ(d.cls, H5T_INTEGER);
    EXPECT_EQ(d.size, 8u);
    EXPECT_EQ(d.sign, H5T_SGN_2);
    EXPECT_EQ(d.dims, (std::vector<hsize_t>{n}));

    const hid_t kind = H5Dopen2(f, (g + "/kind").c_str(), H5P_DEFAULT);
    EXPECT_EQ(string_attribute(kind, "kind_names"), std::string(kind_names_csv()));
    H5Dclose(kind);
  }

  // Values of the last snapshot.
  const Particles expected = sample(6, 2, 2.0);
  std::vector<double> position(6 * 3);
  std::vector<std::uint8_t> kinds(6);
  std::vector<std::int64_t> ids(6);
  const hid_t pd = H5Dopen2(f, "/snapshots/000002/position", H5P_DEFAULT);
  H5Dread(pd, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, position.data());
  H5Dclose(pd);
  const hid_t kd = H5Dopen2(f, "/snapshots/000002/kind", H5P_DEFAULT);
  H5Dread(kd, H5T_NATIVE_UINT8, H5S_ALL, H5S_ALL, H5P_DEFAULT, kinds.data());
  H5Dclose(kd);
  const hid_t id = H5Dopen2(f, "/snapshots/000002/id", H5P_DEFAULT);
  H5Dread(id, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, ids.data());
  H5Dclose(id);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(position[3 * i + 0], expected.position[i].x);
    EXPECT_EQ(position[3 * i + 1], expected.position[i].y);
    EXPECT_EQ(position[3 * i + 2], 0.0);
    EXPECT_EQ(kinds[i], static_cast<std::uint8_t>(expected.kind[i]));
    EXPECT_EQ(ids[i], expected.id[i]);
  }
  H5Fclose(f);
}

TEST(IoSnapshotFile, XdmfListsEverySnapshot) {
  TempDir dir;
  const fs::path h5 = dir.path / "run.h5";
  const std::vector<double> times = {0.0, 0.1 + 0.2, 1.0 / 3.0, 2.5};
  {
    io::SnapshotFile file(h5, 0);
    for (std::size_t k = 0; k < times.size(); ++k)
      file.write(sample(3 + k, 3, 0.0), times[k], static_cast<std::int64_t>(k));
  }
  EXPECT_FALSE(fs::exists(dir.path / "run.xdmf.tmp"));
  const std::string xml = read_text(dir.path / "run.xdmf");
  EXPECT_TRUE(tags_balanced(xml)) << xml;
  EXPECT_NE(xml.find("CollectionType=\"Temporal\""), std::string::npos);
  EXPECT_EQ(count_of(xml, "GridType=\"Uniform\""), times.size());
  EXPECT_EQ(count_of(xml, "TopologyType=\"Polyvertex\""), times.size());
  EXPECT_EQ(count_of(xml, "GeometryType=\"XYZ\""), times.size());

  const std::vector<std::string> time_values = values_of(xml, "<Time Value");
  ASSERT_EQ(time_values.size(), times.size());
  for (std::size_t k = 0; k < times.size(); ++k) {
    double t = -1.0;
    std::from_chars(time_values[k].data(), time_values[k].data() + time_values[k].size(), t);
    EXPECT_EQ(t, times[k]) << time_values[k];  // exact: written with round-trip precision
  }
  const std::vector<std::string> counts = values_of(xml, "NumberOfElements");
  ASSERT_EQ(counts.size(), times.size());
  for (std::size_t k = 0; k < times.size(); ++k) EXPECT_EQ(counts[k], std::to_string(3 + k));

  EXPECT_NE(xml.find(">run.h5:/snapshots/000002/position</DataItem>"), std::string::npos);
  for (const char* a : {"velocity", "pressure", "kind", "id"})
    EXPECT_EQ(count_of(xml, "<Attribute Name=\"" + std::string(a) + "\""), times.size()) << a;
  EXPECT_EQ(count_of(xml, "AttributeType=\"Vector\""), times.size());
  EXPECT_EQ(count_of(xml, "NumberType=\"UChar\" Precision=\"1\""), times.size());
  EXPECT_EQ(count_of(xml, "NumberType=\"Int\" Precision=\"8\""), times.size());
  EXPECT_EQ(count_of(xml, "Dimensions=\"4 3\""), 2u);  // position + velocity of the 4-particle grid
}

TEST(IoSnapshotFile, ReopeningWithKeepCountDeletesLaterSnapshots) {
  TempDir dir;
  const fs::path h5 = dir.path / "run.h5";
  {
    io::SnapshotFile file(h5, 0);
    for (int k = 0; k < 5; ++k) file.write(sample(4, 2, k), 0.1 * k, k);
  }
  {
    io::SnapshotFile file(h5, 3);  // resume from a checkpoint that had written 3 snapshots
    ASSERT_EQ(file.snapshots().size(), 3u);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(file.snapshots()[k].index, k);
      EXPECT_EQ(file.snapshots()[k].time, 0.1 * k);
      EXPECT_EQ(file.snapshots()[k].count, 4u);
    }
    EXPECT_EQ(count_of(read_text(dir.path / "run.xdmf"), "GridType=\"Uniform\""), 3u);
    file.write(sample(9, 2, 3.0), 0.35, 3);
    EXPECT_EQ(file.snapshots().size(), 4u);
    EXPECT_EQ(file.snapshots().back().count, 9u);
  }
  EXPECT_EQ(snapshot_groups(h5), (std::vector<std::string>{"000000", "000001", "000002", "000003"}));
  EXPECT_EQ(count_of(read_text(dir.path / "run.xdmf"), "GridType=\"Uniform\""), 4u);
  {
    io::SnapshotFile file(h5, 100);  // keeps everything there is
    EXPECT_EQ(file.snapshots().size(), 4u);
    EXPECT_EQ(file.snapshots()[3].time, 0.35);
  }
  {
    io::SnapshotFile file(h5, 0);  // fresh start: truncated
    EXPECT_TRUE(file.snapshots().empty());
  }
  EXPECT_TRUE(snapshot_groups(h5).empty());
  EXPECT_EQ(count_of(read_text(dir.path / "run.xdmf"), "GridType=\"Uniform\""), 0u);
}

TEST(IoSnapshotFile, ResumingWithoutAFileStartsOne) {
  TempDir dir;
  io::SnapshotFile file(dir.path / "run.h5", 4);
  EXPECT_TRUE(file.snapshots().empty());
  file.write(sample(2, 2, 0.0), 1.0, 4);
  ASSERT_EQ(file.snapshots().size(), 1u);
  EXPECT_EQ(file.snapshots()[0].index, 4);
}

TEST(IoSnapshotFile, RewritingAnIndexReplacesIt) {
  TempDir dir;
  io::SnapshotFile file(dir.path / "run.h5", 0);
  file.write(sample(2, 2, 0.0), 0.0, 0);
  file.write(sample(3, 2, 0.0), 0.0, 1);
  file.write(sample(5, 2, 0.0), 0.25, 1);
  ASSERT_EQ(file.snapshots().size(), 2u);
  EXPECT_EQ(file.snapshots()[1].count, 5u);
  EXPECT_EQ(file.snapshots()[1].time, 0.25);
  file.close();
  EXPECT_EQ(snapshot_groups(dir.path / "run.h5"), (std::vector<std::string>{"000000", "000001"}));
}

TEST(IoSnapshotFile, IsMovable) {
  TempDir dir;
  io::SnapshotFile a(dir.path / "run.h5", 0);
  a.write(sample(2, 2, 0.0), 0.0, 0);
  io::SnapshotFile b(std::move(a));
  EXPECT_FALSE(a.is_open());  // NOLINT(bugprone-use-after-move): moved-from state is documented
  b.write(sample(2, 2, 0.0), 1.0, 1);
  io::SnapshotFile c(dir.path / "other.h5", 0);
  c = std::move(b);
  c.write(sample(2, 2, 0.0), 2.0, 2);
  EXPECT_EQ(c.snapshots().size(), 3u);
  EXPECT_EQ(c.h5_path(), dir.path / "run.h5");
  expect_error([&] { b.write(sample(1, 2, 0.0), 0.0, 0); }, {"closed"});
}

TEST(IoSnapshotFile, ErrorsNameTheFileAndOperation) {
  TempDir dir;
  const fs::path missing_dir = dir.path / "nope" / "run.h5";
  expect_error([&] { io::SnapshotFile file(missing_dir, 0); }, {missing_dir.string(), "creating"});

  const fs::path foreign = dir.path / "foreign.h5";
  {
    const hid_t f = H5Fcreate(foreign.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    H5Fclose(f);
  }
  expect_error([&] { io::SnapshotFile file(foreign, 2); }, {foreign.string(), "format"});

  io::SnapshotFile file(dir.path / "run.h5", 0);
  file.write(sample(2, 2, 0.0), 0.0, 0);
  expect_error([&] { file.write(sample(2, 3, 0.0), 0.0, 1); }, {"run.h5", "dimension 3", "dimension 2"});
  expect_error([&] { file.write(sample(2, 2, 0.0), 0.0, -1); }, {"run.h5", "negative"});
  Particles broken = sample(3, 2, 0.0);
  broken.pressure.pop_back();
  expect_error([&] { file.write(broken, 0.0, 1); }, {"run.h5", "/snapshots/000001", "different lengths"});
  EXPECT_EQ(file.snapshots().size(), 1u);  // the failed write left nothing behind
}
