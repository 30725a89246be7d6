// Bends a bar with the installed library and checks the result the way a user's program would.
#include <arap/primitive_meshes.h>
#include <arap/solver.h>
#include <arap/version.h>

#include <cstdio>

int main() {
  const arap::MeshData bar = arap::makeBox({1, 4, 1}, {4, 16, 4});
  arap::Constraints constraints;
  arap::HandleGroup top;
  for (int v = 0; v < bar.positions.rows(); ++v) {
    if (bar.positions(v, 1) <= 0.01) constraints.stable.push_back(v);
    if (bar.positions(v, 1) >= 3.99) top.vertices.push_back(v);
  }
  top.motion.translation = Eigen::Vector3d(1, 0, 0);
  constraints.handles.push_back(top);
  arap::SolverOptions options;
  arap::ArapSolver solver(bar.positions, bar.triangles, options);
  solver.setConstraints(constraints);
  const arap::SolveReport report = solver.solve();
  const double moved = solver.positions()(top.vertices.front(), 0) - bar.positions(top.vertices.front(), 0);
  const double pinned = (solver.positions().row(constraints.stable.front()) -
                         bar.positions.row(constraints.stable.front())).norm();
  std::printf("arap %s (%s): %d iterations, the top moved by %.6f, the bottom by %.1g\n", arap::version(),
              arap::buildCommit(), report.iterations, moved, pinned);
  return report.iterations > 0 && moved > 0.999 && moved < 1.001 && pinned == 0 ? 0 : 1;
}
