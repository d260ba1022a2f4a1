#include "planner/pf/tree.hpp"

#include <algorithm>

namespace pfdrive::planner {

void Tree::reset(const TreeNode& root) {
  nodes_.clear();
  nodes_.push_back(root);
  nodes_.back().parent = -1;
}

int Tree::add(const TreeNode& node) {
  nodes_.push_back(node);
  return size() - 1;
}

void Tree::compact(const std::vector<char>& keep) {
  remap_.assign(nodes_.size(), -1);
  int next = 0;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    if (!keep[i]) continue;
    TreeNode n = nodes_[i];
    n.parent = n.parent >= 0 ? remap_[static_cast<std::size_t>(n.parent)] : -1;
    remap_[i] = next;
    nodes_[static_cast<std::size_t>(next++)] = n;
  }
  nodes_.resize(static_cast<std::size_t>(next));
}

int Tree::reroot(int new_root) {
  if (new_root <= 0 || new_root >= size()) return 0;
  // Parents precede children: a node descends from new_root when its parent does.
  std::vector<char> keep(nodes_.size(), 0);
  keep[static_cast<std::size_t>(new_root)] = 1;
  for (std::size_t i = static_cast<std::size_t>(new_root) + 1; i < nodes_.size(); ++i) {
    const int p = nodes_[i].parent;
    keep[i] = p >= 0 && keep[static_cast<std::size_t>(p)];
  }
  const int before = size();
  nodes_[static_cast<std::size_t>(new_root)].parent = -1;
  compact(keep);
  return before - size();
}

int Tree::prune(const std::function<bool(int)>& keep_fn) {
  if (nodes_.empty()) return 0;
  std::vector<char> keep(nodes_.size(), 0);
  keep[0] = 1;
  for (std::size_t i = 1; i < nodes_.size(); ++i) {
    const int p = nodes_[i].parent;
    keep[i] = p >= 0 && keep[static_cast<std::size_t>(p)] && keep_fn(static_cast<int>(i));
  }
  const int before = size();
  compact(keep);
  return before - size();
}

std::vector<int> Tree::pathTo(int node) const {
  std::vector<int> path;
  for (int i = node; i >= 0; i = nodes_[static_cast<std::size_t>(i)].parent) path.push_back(i);
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace pfdrive::planner
