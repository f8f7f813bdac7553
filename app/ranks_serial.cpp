// ranks.hpp without MPI (FREETRIM_MPI off): one process, rank 0 of 1.
#include <stdexcept>

#include "ranks.hpp"

namespace ft::app {

namespace {
const Ranks g_ranks;
}

RankScope::RankScope(int*, char***) {}
RankScope::~RankScope() = default;
int RankScope::failed(int code) { return code; }
const Ranks& ranks() { return g_ranks; }
bool any_rank(bool yes) { return yes; }
std::vector<double> gather_on_root(const std::vector<double>& mine) { return mine; }
void quiet_barrier() {}
void broadcast_mesh(mesh::TetMesh&, nlohmann::ordered_json&) {}
std::unique_ptr<parallel::Distribution> make_distribution(const parallel::SubMesh&) {
  throw std::logic_error("make_distribution: built without MPI (FREETRIM_MPI off)");
}

}  // namespace ft::app
