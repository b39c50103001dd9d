#include <gtest/gtest.h>

#include <random>

#include "forcedist/program.hpp"
#include "test_support.hpp"

using namespace forcedist;

namespace {

ContactModel randomContact(std::mt19937& rng, int index) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ContactCommon common;
  common.name = "c" + std::to_string(index);
  common.pose = Pose::fromRpy(Vector3d(u(rng), u(rng), u(rng)), Vector3d(u(rng), u(rng), 3 * u(rng)));
  common.friction = 0.5;
  if (index % 2 == 0) return ContactModel("point", common, {Vector3d::Zero()});
  ConvexPolygon polygon = ConvexPolygon::rectangle({0.2, 0.1}, {0.02, 0});
  std::vector<Vector3d> points;
  for (const Vector2d& v : polygon.vertices()) points.emplace_back(v.x(), v.y(), 0);
  return ContactModel("polygon", common, points, polygon);
}

}  // namespace

TEST(WrenchMap, ReproducesTheNetWrenchOfKnownForces) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-100.0, 100.0);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<ContactModel> contacts;
    const int n = 1 + trial % 5;
    for (int i = 0; i < n; ++i) contacts.push_back(randomContact(rng, i));
    Program program(contacts, {});
    VectorXd x(program.numVariables());
    for (int i = 0; i < x.size(); ++i) x[i] = u(rng);

    // Direct sum of each world force and its moment about a reference point.
    const Vector3d reference(0.3, -0.2, 0.5);
    Vector3d force = Vector3d::Zero(), moment = Vector3d::Zero();
    for (const ForceBlock& f : program.forces()) {
      const Pose& pose = contacts[f.contact].pose();
      const Vector3d world_force = pose.rotation * x.segment<3>(f.offset);
      force += world_force;
      moment += (pose.toWorld(f.point) - reference).cross(world_force);
    }
    Wrench w;
    w.force = force;
    w.moment = moment;
    w.reference_point = reference;
    program.setWrench(w);
    const Vector6d ax = program.wrenchMap() * x;
    EXPECT_LT((ax - program.wrenchTarget()).cwiseAbs().maxCoeff(), 1e-10) << "trial " << trial;
  }
}

TEST(WrenchMap, FollowsPoseUpdates) {
  std::mt19937 rng(3);
  std::vector<ContactModel> contacts = {randomContact(rng, 1), randomContact(rng, 2)};
  Program program(contacts, {});
  VectorXd x = VectorXd::Random(program.numVariables());
  const Pose moved = Pose::fromRpy(Vector3d(1, 2, 3), Vector3d(0.1, 0.2, 0.3));
  program.setPose(0, moved);
  Vector3d force = Vector3d::Zero();
  for (const ForceBlock& f : program.forces())
    force += (f.contact == 0 ? moved.rotation : contacts[1].pose().rotation) * x.segment<3>(f.offset);
  EXPECT_LT((program.wrenchMap().topRows<3>() * x - force).norm(), 1e-12);
}

TEST(Pose, RpyFollowsUrdfConvention) {
  // R = Rz(yaw) Ry(pitch) Rx(roll): roll first about the fixed x axis.
  const Matrix3d R = rotationFromRpy(Vector3d(M_PI / 2, 0, M_PI / 2));
  // x → (Rz 90°) y; z → (Rx 90°) −y → (Rz 90°) x.
  EXPECT_TRUE((R * Vector3d::UnitX()).isApprox(Vector3d::UnitY(), 1e-12));
  EXPECT_TRUE((R * Vector3d::UnitZ()).isApprox(Vector3d::UnitX(), 1e-12));
}

TEST(Wrench, MomentAboutAnotherPoint) {
  Wrench w;
  w.force = Vector3d(0, 0, 100);
  w.moment = Vector3d::Zero();
  w.reference_point = Vector3d(0.1, 0, 0);
  // A vertical force through x = 0.1 has moment −10 N·m about y at the origin.
  EXPECT_TRUE(w.momentAbout(Vector3d::Zero()).isApprox(Vector3d(0, -10, 0)));
}
