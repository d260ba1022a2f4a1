#pragma once
// The planner's tree (paper, Sec. IV-A): vertices are MMSE states with their timestamp and accumulated cost
// C, edges the MMSE inputs that lead to them. Nodes are stored parent-before-child, so one forward pass
// decides what descends from what; re-rooting keeps the new root and its descendants only.
#include <functional>
#include <vector>

#include "model/vehicle_model.hpp"
#include "planner/planner.hpp"

namespace pfdrive::planner {

struct TreeNode {
  model::State x = model::State::Zero();
  double t_s = 0.0;
  double cost = 0.0;                         // C: accumulated from the root
  int parent = -1;                           // -1 for the root
  model::Input u_in = model::Input::Zero();  // the edge from the parent
  Mode mode = Mode::kStayLane;
  int target_lane = 0;
  int call = -1;  // the Algorithm-2 call of this cycle that added the node (-1 if older)
};

class Tree {
 public:
  void reset(const TreeNode& root);
  int add(const TreeNode& node);  // the node's parent must exist; returns its index
  bool empty() const { return nodes_.empty(); }
  int size() const { return static_cast<int>(nodes_.size()); }
  const TreeNode& node(int i) const { return nodes_[static_cast<std::size_t>(i)]; }
  TreeNode& node(int i) { return nodes_[static_cast<std::size_t>(i)]; }
  static constexpr int kRoot = 0;

  // Algorithm 1, lines 3-4: `new_root` becomes the root; every node that does not descend from it is
  // deleted. Returns the number of nodes deleted.
  int reroot(int new_root);
  // Deletes every node (but the root) for which keep(i) is false, with all its descendants.
  int prune(const std::function<bool(int)>& keep);
  // Node indices from the root to `node`, both included.
  std::vector<int> pathTo(int node) const;

 private:
  std::vector<TreeNode> nodes_;
  std::vector<int> remap_;
  void compact(const std::vector<char>& keep);
};

}  // namespace pfdrive::planner
