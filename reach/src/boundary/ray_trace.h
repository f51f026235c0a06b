#pragma once
// The ray-shooting tracer (trace_boundary, boundary.h) as named stages over one shared state. The stages
// run in this order, each in the file that says what it does:
//   rays.cpp        1. start: the extremes, the extent, centre and scale     start()
//                   2. is the centre reachable?                               check_centre()
//                   3. base rays: uniform chains, the extremes as vertices,   base_rays(), sag_rays()
//                      then rays where the polygon sags most
//                   4. the base vertices refined to tol, their probes          refine_vertices(), probes()
//   refinement.cpp  5. targeted refinement: rays through reachable targets    targeted_refinement()
//                      left outside, and branch propagation from their vertices
//   rays.cpp        6. the polygon in angle order                             finish()
// Every batch of solves is fixed before it runs (its tasks depend only on state from before the batch), so
// the vertices do not depend on the number of workers.
#include <array>
#include <vector>

#include "parallel.h"
#include "solve.h"

namespace seahop::boundary_detail {

class RayTrace {
 public:
  RayTrace(const Params& p, const BoundaryOptions& o, BoundaryResult& r);
  bool start();  // false: the result is final (no neutral angle, no touchdown, nothing reachable)
  void check_centre();
  void base_rays();
  void sag_rays();
  void refine_vertices();
  void probes();
  void targeted_refinement();
  void finish();

 private:
  struct Vertex {
    double angle;  // in [th0, th0 + 2 pi)
    std::array<double, 3> apex;
    ocp::StanceTrajectory motion;
    double error;                  // estimated discretisation error (NaN: none)
    std::array<double, 3> coarse;  // its optimum on the starting mesh
    int ray = -1;     // ray index (-1: an extreme)
    int record = -1;  // its solve record in r.solves while not yet refined (-1: refined, or an extreme)
    ocp::StanceSolution pending;  // the starting-mesh optimum awaiting refinement (record >= 0)
  };
  // Star-shapedness probe of a vertex: the middle of the segment centre -> vertex must be reachable too.
  struct Probe {
    int index;
    double angle;
    std::array<double, 3> apex;
    ocp::StanceTrajectory motion;
  };

  Attempted solve_ray(double th, const std::vector<ocp::StanceTrajectory>& near, bool refine = true) const;
  Attempted solve_probe(const Probe& q) const;
  void account_probe(const Attempted& pr);
  bool shoot(double th, Attempted&& solved, const Point2* target = nullptr);
  void by_angle();
  double ray_angle(double th) const;   // [th0, th0 + 2 pi) -> the plain angle a ray is shot at
  double normalised(double th) const;  // any angle -> [th0, th0 + 2 pi)
  void ray_progress(long add);
  Region polygon() const;
  void count_outside(const Region& reg, int& n, double& worst) const;
  Attempted propagation_try(size_t from, size_t j) const;
  void propagate_chain(size_t from, size_t j, int dir, Attempted a);
  void propagate(const std::vector<double>& angles);

  const Params& p_;
  const BoundaryOptions& o_;
  BoundaryResult& r_;
  TraceStart start_;
  std::vector<const Attempted*> good_;  // the extremes that solved
  const Attempted* first_ = nullptr;    // the first good extreme: the first ray points at it
  double cx_ = 0, cy_ = 0;              // the centre
  double th0_ = 0;                      // the angle of the first ray
  int points_ = 0;                      // rays of the base trace
  int base_points_ = 0;                 // of which uniform in angle
  ocp::StanceTrajectory center_motion_;
  Accuracy vertex_accuracy_;
  bool adaptive_ = false;
  std::vector<Vertex> found_;
  int ray_index_ = 0;
  long rays_done_ = 0;
  std::vector<Probe> pending_probes_;  // solved as one batch after the base rays and each refinement round
  bool last_short_ = false;            // the last refinement ray stopped short of its target
  Region current_;                     // the polygon before a refinement ray
};

}  // namespace seahop::boundary_detail
