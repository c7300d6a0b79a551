// Particle dumps hold exactly the chosen particles, with their run indices.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "inundate/simulation/io/particle_dump.hpp"

#include "io_test_support.hpp"

namespace fs = std::filesystem;
using namespace inundate::sim;

namespace {

using inundate::sim::testing::TempDir;

Particles sample(std::size_t n) {
  Particles p;
  p.dimension = 2;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = 0.25 * static_cast<double>(i);
    p.add({x, -x, 0.0}, static_cast<Kind>(i % kKindCount), {0.0, 1.0, 0.0}, static_cast<std::int32_t>(i % 3) - 1);
    p.velocity[i] = {x + 0.5, 0.0, 0.0};
    p.pressure[i] = 10.0 * x;
    p.id[i] = static_cast<std::int64_t>(1000 + i);
    p.wall_ref[i] = static_cast<std::int32_t>(i) - 1;
  }
  return p;
}

template <class T>
std::vector<T> read_all(hid_t f, const char* name, hid_t mem_type, std::size_t values) {
  std::vector<T> out(values);
  const hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
  EXPECT_GE(d, 0) << name;
  const hid_t s = H5Dget_space(d);
  EXPECT_EQ(static_cast<std::size_t>(H5Sget_simple_extent_npoints(s)), values) << name;
  H5Sclose(s);
  H5Dread(d, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
  H5Dclose(d);
  return out;
}

std::string string_attribute(hid_t obj, const char* name) {
  const hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
  const hid_t t = H5Aget_type(a);
  std::string s(H5Tget_size(t), '\0');
  H5Aread(a, t, s.data());
  H5Tclose(t);
  H5Aclose(a);
  return s.substr(0, s.find('\0'));
}

}  // namespace

TEST(IoParticleDump, WritesJustTheChosenParticles) {
  TempDir dir;
  const fs::path path = dir.path / "failure_dump.h5";
  const Particles p = sample(10);
  const std::vector<std::size_t> chosen = {7, 2, 9};
  io::write_particle_dump(path, p, chosen, 0.1 + 0.2, "pressure solve diverged");
  EXPECT_FALSE(fs::exists(dir.path / "failure_dump.h5.tmp"));

  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  EXPECT_EQ(string_attribute(f, "format"), "inundate-dump-1");
  EXPECT_EQ(string_attribute(f, "reason"), "pressure solve diverged");
  double time = 0.0;
  const hid_t ta = H5Aopen(f, "time", H5P_DEFAULT);
  H5Aread(ta, H5T_NATIVE_DOUBLE, &time);
  H5Aclose(ta);
  EXPECT_EQ(time, 0.1 + 0.2);

  const auto index = read_all<std::int64_t>(f, "index", H5T_NATIVE_INT64, 3);
  const auto position = read_all<double>(f, "position", H5T_NATIVE_DOUBLE, 9);
  const auto velocity = read_all<double>(f, "velocity", H5T_NATIVE_DOUBLE, 9);
  const auto normal = read_all<double>(f, "normal", H5T_NATIVE_DOUBLE, 9);
  const auto pressure = read_all<double>(f, "pressure", H5T_NATIVE_DOUBLE, 3);
  const auto kind = read_all<std::uint8_t>(f, "kind", H5T_NATIVE_UINT8, 3);
  const auto id = read_all<std::int64_t>(f, "id", H5T_NATIVE_INT64, 3);
  const auto wall_ref = read_all<std::int32_t>(f, "wall_ref", H5T_NATIVE_INT32, 3);
  const auto body = read_all<std::int32_t>(f, "body", H5T_NATIVE_INT32, 3);
  for (std::size_t j = 0; j < chosen.size(); ++j) {
    const std::size_t i = chosen[j];
    EXPECT_EQ(index[j], static_cast<std::int64_t>(i));
    EXPECT_EQ(position[3 * j], p.position[i].x);
    EXPECT_EQ(position[3 * j + 1], p.position[i].y);
    EXPECT_EQ(velocity[3 * j], p.velocity[i].x);
    EXPECT_EQ(normal[3 * j + 1], p.normal[i].y);
    EXPECT_EQ(pressure[j], p.pressure[i]);
    EXPECT_EQ(kind[j], static_cast<std::uint8_t>(p.kind[i]));
    EXPECT_EQ(id[j], p.id[i]);
    EXPECT_EQ(wall_ref[j], p.wall_ref[i]);
    EXPECT_EQ(body[j], p.body[i]);
  }
  const hid_t kd = H5Dopen2(f, "kind", H5P_DEFAULT);
  EXPECT_EQ(string_attribute(kd, "kind_names"), std::string(kind_names_csv()));
  H5Dclose(kd);
  H5Fclose(f);

  std::ifstream in(dir.path / "failure_dump.xdmf");
  std::stringstream xml;
  xml << in.rdbuf();
  EXPECT_NE(xml.str().find("NumberOfElements=\"3\""), std::string::npos) << xml.str();
  EXPECT_NE(xml.str().find(">failure_dump.h5:/index</DataItem>"), std::string::npos) << xml.str();
}

TEST(IoParticleDump, EmptySelectionIsAValidFile) {
  TempDir dir;
  const fs::path path = dir.path / "dump.h5";
  io::write_particle_dump(path, sample(4), {}, 1.0, "nothing to show");
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const hid_t d = H5Dopen2(f, "position", H5P_DEFAULT);
  const hid_t s = H5Dget_space(d);
  EXPECT_EQ(H5Sget_simple_extent_npoints(s), 0);
  H5Sclose(s);
  H5Dclose(d);
  H5Fclose(f);
}

TEST(IoParticleDump, RefusesAnIndexOutOfRange) {
  TempDir dir;
  const fs::path path = dir.path / "dump.h5";
  try {
    io::write_particle_dump(path, sample(4), {1, 4}, 0.0, "x");
    ADD_FAILURE() << "no exception thrown";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("index 4"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_empty(dir.path));
}
