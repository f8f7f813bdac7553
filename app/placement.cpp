#include "placement.hpp"

#include <exception>
#include <filesystem>

#include "io/output_file.hpp"
#include "parallel/partition.hpp"

namespace ft::app {

namespace fs = std::filesystem;

namespace {
// A rank's piece of the file `p`, relative to p's folder.
fs::path piece_file(const fs::path& p, int rank, int ranks) {
  return fs::path("pieces") /
         (p.stem().string() + "_" + std::to_string(rank) + "_of_" + std::to_string(ranks) + p.extension().string());
}
}  // namespace

Placement::Placement(const mesh::TetMesh& whole) : whole_(whole) {
  const Ranks& r = ranks();
  if (!r.distributed()) return;
  // Every rank partitions the same mesh the same way (METIS with a fixed seed).
  piece_ = parallel::extract_sub_mesh(whole, parallel::partition_cells(whole, r.ranks), r.rank);
  d_ = make_distribution(piece_);
}

std::string piece_path(const std::string& path) {
  if (!ranks().distributed()) return path;
  const fs::path p(path);
  return (p.parent_path() / piece_file(p, ranks().rank, ranks().ranks)).string();
}

std::string pvtu_name(const std::string& vtu_path) { return fs::path(vtu_path).replace_extension(".pvtu").string(); }

template <class Write>
std::string Placement::write_pieces(const std::string& path, const Write& write) const {
  if (!d_) {
    write(path);
    return path;
  }
  const std::string mine = piece_path(path);
  std::string error;
  std::vector<io::CellArray> arrays;
  try {
    fs::create_directories(fs::path(mine).parent_path());
    arrays = write(mine);
  } catch (const std::exception& e) {
    error = e.what();
  }
  // Every rank learns whether all wrote before rank 0 points ParaView at the pieces.
  if (any_rank(!error.empty()))
    throw io::OutputError(error.empty() ? path + ": another rank could not write its piece" : error);
  const std::string summary = pvtu_name(path);
  if (root()) {
    std::vector<std::string> pieces;
    for (int k = 0; k < ranks().ranks; ++k) pieces.push_back(piece_file(path, k, ranks().ranks).string());
    io::write_pvtu(summary, pieces, arrays);
  }
  return summary;
}

std::string Placement::write_fields(const std::string& path, const mesh::TetMesh& m, const std::vector<flow::State>& q,
                                    const flow::FreeStream& fs, const std::vector<int32_t>* fallback_steps,
                                    const std::vector<double>* density_residual) const {
  const mesh::Index cells = d_ ? piece_.n_owned : -1;
  return write_pieces(path, [&](const std::string& file) {
    return io::write_volume_fields(file, m, q, fs, fallback_steps, density_residual, cells);
  });
}

std::string Placement::write_surface(const std::string& path, const mesh::TetMesh& m,
                                     const std::vector<double>& boundary_pressure, const flow::FreeStream& fs) const {
  const mesh::Index cells = d_ ? piece_.n_owned : -1;
  return write_pieces(
      path, [&](const std::string& file) { return io::write_body_surface(file, m, boundary_pressure, fs, cells); });
}

}  // namespace ft::app
