#include "seam/path_ordering.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <unordered_map>

#include "core/errors.h"
#include "core/grid_key.h"

namespace seamline::seam {

namespace {

// Distances from `source` and each node's predecessor on its shortest path.
void dijkstra(const std::vector<std::vector<std::pair<int, double>>>& graph, int source, std::vector<double>& dist,
              std::vector<int>& prev) {
  dist.assign(graph.size(), std::numeric_limits<double>::infinity());
  prev.assign(graph.size(), -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  dist[source] = 0;
  queue.push({0, source});
  while (!queue.empty()) {
    const auto [d, u] = queue.top();
    queue.pop();
    if (d > dist[u]) continue;
    for (const auto& [v, w] : graph[u])
      if (d + w < dist[v]) {
        dist[v] = d + w;
        prev[v] = u;
        queue.push({dist[v], v});
      }
  }
}

int farthest(const std::vector<double>& dist) {
  int best = 0;
  for (std::size_t i = 0; i < dist.size(); ++i)
    if (std::isfinite(dist[i]) && dist[i] > dist[best]) best = static_cast<int>(i);
  return best;
}

using Graph = std::vector<std::vector<std::pair<int, double>>>;  // per node: (neighbour, distance)

// The marked points binned into voxels of `voxel` (metres): the graph's nodes are their centroids.
struct VoxelNodes {
  std::unordered_map<std::uint64_t, int> voxelOf;  // cell key -> node
  std::vector<Eigen::Vector3d> nodes;
};

VoxelNodes voxelNodes(const PointCloud& cloud, const std::vector<std::uint32_t>& indices, double voxel) {
  VoxelNodes vn;
  std::vector<Eigen::Vector3d> sum;
  std::vector<int> count;
  for (std::uint32_t i : indices) {
    const Eigen::Vector3d q = cloud.points[i].cast<double>();
    const auto [it, fresh] = vn.voxelOf.emplace(cellKey(q, voxel), static_cast<int>(sum.size()));
    if (fresh) {
      sum.emplace_back(Eigen::Vector3d::Zero());
      count.push_back(0);
    }
    sum[it->second] += q;
    ++count[it->second];
  }
  const int N = static_cast<int>(sum.size());
  if (N < 3)
    throw Error("too few marked points for a path: " + std::to_string(indices.size()) + " points in " +
                std::to_string(N) + " voxel(s)");
  vn.nodes.resize(N);
  for (int k = 0; k < N; ++k) vn.nodes[k] = sum[k] / count[k];
  return vn;
}

// Edges between nodes within `link` (metres; a grid of that size finds them).
Graph linkNodes(const std::vector<Eigen::Vector3d>& nodes, double link) {
  const int N = static_cast<int>(nodes.size());
  std::unordered_map<std::uint64_t, std::vector<int>> grid;
  for (int k = 0; k < N; ++k) grid[cellKey(nodes[k], link)].push_back(k);
  Graph graph(N);
  for (int k = 0; k < N; ++k)
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = grid.find(cellKey(nodes[k], link, dx, dy, dz));
          if (it == grid.end()) continue;
          for (int j : it->second) {
            const double d = (nodes[j] - nodes[k]).norm();
            if (j != k && d <= link) graph[k].push_back({j, d});
          }
        }
  return graph;
}

// A closed loop: its longest shortest path (chain, from a to b) is half of it,
// and the other half lies away from that path. Then the way back from b to a
// through the nodes off the first half closes the ring: chain gets it, true.
bool closeLoop(const std::vector<Eigen::Vector3d>& nodes, const Graph& graph, int a, int b, double link,
               std::vector<int>& chain) {
  const int N = static_cast<int>(nodes.size());
  std::vector<char> near(N, 0);
  const double cover2 = 4.0 * link * link;
  for (int k = 0; k < N; ++k)
    for (int c : chain)
      if ((nodes[k] - nodes[c]).squaredNorm() <= cover2) {
        near[k] = 1;
        break;
      }
  int off = 0;
  for (int k = 0; k < N; ++k) off += !near[k];
  if (off * 4 > N) {
    // The graph without the first half's interior (its ends stay, to join at).
    Graph rest(N);
    const auto ends = [&](int k) {
      return (nodes[k] - nodes[a]).squaredNorm() <= cover2 || (nodes[k] - nodes[b]).squaredNorm() <= cover2;
    };
    for (int k = 0; k < N; ++k) {
      if (near[k] && !ends(k)) continue;
      for (const auto& [j, w] : graph[k])
        if (!near[j] || ends(j)) rest[k].push_back({j, w});
    }
    std::vector<double> d2;
    std::vector<int> p2;
    dijkstra(rest, b, d2, p2);
    if (std::isfinite(d2[a])) {
      std::vector<int> back;
      for (int v = p2[a]; v >= 0 && v != b; v = p2[v]) back.push_back(v);
      std::reverse(back.begin(), back.end());  // from b's side to a's
      chain.insert(chain.end(), back.begin(), back.end());
      chain.push_back(a);
      return true;
    }
  }
  return false;
}

// The arc length along the backbone of q's nearest point on segment k, and its squared distance.
void onSegment(const std::vector<Eigen::Vector3d>& backbone, const std::vector<double>& cum, const Eigen::Vector3d& q,
               int k, double& d2, double& arc) {
  const Eigen::Vector3d& s0 = backbone[k];
  const Eigen::Vector3d seg = backbone[k + 1] - s0;
  const double t = std::clamp((q - s0).dot(seg) / std::max(1e-18, seg.squaredNorm()), 0.0, 1.0);
  d2 = (s0 + t * seg - q).squaredNorm();
  arc = cum[k] + t * seg.norm();
}

// Each voxel's centroid onto its nearest backbone segment (a grid of `cell` over
// the segments' ends): -1 for a voxel with no segment's end in its 27 cells.
std::vector<int> nearestSegments(const std::vector<Eigen::Vector3d>& nodes,
                                 const std::vector<Eigen::Vector3d>& backbone, const std::vector<double>& cum,
                                 double cell) {
  const int N = static_cast<int>(nodes.size());
  std::unordered_map<std::uint64_t, std::vector<int>> segGrid;
  for (std::size_t k = 0; k + 1 < backbone.size(); ++k)
    segGrid[cellKey(backbone[k], cell)].push_back(static_cast<int>(k));
  std::vector<int> nearestSegment(N, -1);
  for (int v = 0; v < N; ++v) {
    double best = std::numeric_limits<double>::infinity();
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = segGrid.find(cellKey(nodes[v], cell, dx, dy, dz));
          if (it == segGrid.end()) continue;
          for (int k : it->second) {
            double d2, arc;
            onSegment(backbone, cum, nodes[v], k, d2, arc);
            if (d2 < best) {
              best = d2;
              nearestSegment[v] = k;
            }
          }
        }
  }
  return nearestSegment;
}

// Each point onto the segments next to its voxel's: out.arc and out.points in
// arc order, points far from the backbone left out.
void projectPoints(const PointCloud& cloud, const std::vector<std::uint32_t>& indices, const VoxelNodes& vn,
                   const std::vector<double>& cum, const SeamParams& p, OrderedPoints& out) {
  const double cell = std::max(p.link_distance, 2 * p.voxel_size);
  const int segments = static_cast<int>(out.backbone.size()) - 1;
  const std::vector<int> nearestSegment = nearestSegments(vn.nodes, out.backbone, cum, cell);
  std::vector<std::pair<double, Eigen::Vector3d>> projected;
  projected.reserve(indices.size());
  // The window of segments around a voxel's covers a voxel's extent on the backbone.
  const int window = 2 + static_cast<int>(std::ceil(p.voxel_size / std::max(1e-6, out.length / segments)));
  for (std::uint32_t i : indices) {
    const Eigen::Vector3d q = cloud.points[i].cast<double>();
    const int k0 = nearestSegment[vn.voxelOf.at(cellKey(q, p.voxel_size))];
    if (k0 < 0) continue;  // a voxel away from the backbone (a branch, another stroke)
    double best = std::numeric_limits<double>::infinity(), bestArc = 0;
    for (int k = std::max(0, k0 - window); k <= std::min(segments - 1, k0 + window); ++k) {
      double d2, arc;
      onSegment(out.backbone, cum, q, k, d2, arc);
      if (d2 < best) {
        best = d2;
        bestArc = arc;
      }
    }
    // Points far from the backbone are left out.
    if (best <= 4 * cell * cell) projected.emplace_back(bestArc, q);
  }
  std::sort(projected.begin(), projected.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  for (const auto& [s, q] : projected) {
    out.arc.push_back(s);
    out.points.push_back(q);
  }
}

}  // namespace

OrderedPoints orderAlongPath(const PointCloud& cloud, const std::vector<std::uint32_t>& indices, const SeamParams& p) {
  const VoxelNodes vn = voxelNodes(cloud, indices, p.voxel_size);
  const std::vector<Eigen::Vector3d>& nodes = vn.nodes;
  const Graph graph = linkNodes(nodes, p.link_distance);
  // Two sweeps: the farthest node from anywhere is one end, the farthest from it the other.
  std::vector<double> dist;
  std::vector<int> prev;
  dijkstra(graph, 0, dist, prev);
  const int a = farthest(dist);
  dijkstra(graph, a, dist, prev);
  const int b = farthest(dist);
  OrderedPoints out;
  std::vector<int> chain;
  for (int v = b; v >= 0; v = prev[v]) chain.push_back(v);
  std::reverse(chain.begin(), chain.end());
  out.closed = closeLoop(nodes, graph, a, b, p.link_distance, chain);
  for (int v : chain) out.backbone.push_back(nodes[v]);
  if (out.backbone.size() < 3)
    throw Error("the marked points do not form a path (its longest stretch has " + std::to_string(out.backbone.size()) +
                " nodes)");
  std::vector<double> cum(out.backbone.size(), 0);
  for (std::size_t k = 1; k < out.backbone.size(); ++k)
    cum[k] = cum[k - 1] + (out.backbone[k] - out.backbone[k - 1]).norm();
  out.length = cum.back();
  projectPoints(cloud, indices, vn, cum, p, out);
  return out;
}

}  // namespace seamline::seam