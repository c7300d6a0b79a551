#pragma once
// The snapshot series of a run: DIR/run.h5 plus its sidecar DIR/run.xdmf, which ParaView opens
// as a time series (File > Open > run.xdmf, "XDMF Reader" / "Xdmf3ReaderT").
//
// run.h5 layout (format "inundate-run-1"):
//   /                       attributes: format = "inundate-run-1" (string), dimension (int32, 2 or 3;
//                           written with the first snapshot)
//   /snapshots/NNNNNN       one group per snapshot, NNNNNN = index with 6 digits (more past 999999);
//                           attribute time (float64)
//     position   N x 3 float64 (z = 0 in 2D)
//     velocity   N x 3 float64
//     pressure   N     float64
//     kind       N     uint8, attribute kind_names = "fluid,wall,dummy,body,open" (value k = k-th name)
//     id         N     int64
//
// Serial HDF5: use from one thread. Errors throw std::runtime_error naming the file and operation.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include "inundate/simulation/particles.hpp"

namespace inundate::sim::io {

inline constexpr const char* kRunFormat = "inundate-run-1";

struct SnapshotRecord {
  std::int64_t index = 0;
  double time = 0.0;
  std::size_t count = 0;  // particles in the snapshot
};

class SnapshotFile {
 public:
  // Opens or creates `h5_path` (and owns the sidecar with extension .xdmf next to it).
  //  - keep_count == 0: a fresh start; an existing file is truncated.
  //  - keep_count > 0 (resuming from a checkpoint that had written keep_count snapshots): the
  //    existing file is opened and every snapshot with index >= keep_count is deleted; a missing
  //    file is created empty. An existing file that is not an inundate run file is refused.
  // The sidecar is rewritten to match what the file holds.
  SnapshotFile(std::filesystem::path h5_path, std::int64_t keep_count);
  ~SnapshotFile();
  SnapshotFile(SnapshotFile&& other) noexcept;
  SnapshotFile& operator=(SnapshotFile&& other) noexcept;
  SnapshotFile(const SnapshotFile&) = delete;
  SnapshotFile& operator=(const SnapshotFile&) = delete;

  // Writes snapshot `index` (replacing one of that index, if any), flushes the file and
  // rewrites the sidecar. On failure the partial group is removed before throwing.
  // `bodies` (optional, 13 numbers per rigid body: position, orientation w x y z, velocity, angular velocity)
  // goes into the snapshot as dataset `bodies` (B x 13 float64).
  void write(const Particles& p, double time, std::int64_t index, const std::vector<double>* bodies = nullptr);

  // Closes the file now (the destructor does it too, silently); throws if closing fails.
  void close();
  bool is_open() const { return file_id_ >= 0; }

  // Snapshots in the file, in increasing index.
  const std::vector<SnapshotRecord>& snapshots() const { return records_; }
  const std::filesystem::path& h5_path() const { return h5_path_; }
  const std::filesystem::path& xdmf_path() const { return xdmf_path_; }

 private:
  void read_records();
  void write_xdmf() const;

  std::filesystem::path h5_path_;
  std::filesystem::path xdmf_path_;
  std::int64_t file_id_ = -1;  // hid_t of the open file
  std::optional<int> dimension_;
  std::vector<SnapshotRecord> records_;
};

}  // namespace inundate::sim::io
