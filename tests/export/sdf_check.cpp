// sdf_check: loads an SDF file with libsdformat, the library Gazebo reads models with, and prints
// what it understood, one line each, for the export tests to compare with the robot:
//   error: <each problem libsdformat reports>        (then exit status 1)
//   model <name> links <n> joints <n> mass <kg> z <height of the model frame, m>
//   link <name> mass <kg> z <height of its frame in the model, m>
//   joint <name> parent <link> child <link> axis <x> <y> <z> lower <rad> upper <rad> effort <N·m> velocity
//   <rad/s>
#include <cstdio>

#include <sdf/Joint.hh>
#include <sdf/JointAxis.hh>
#include <sdf/Link.hh>
#include <sdf/Model.hh>
#include <sdf/Root.hh>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: sdf_check FILE.sdf\n");
    return 2;
  }
  sdf::Root root;
  const sdf::Errors errors = root.Load(argv[1]);
  for (const sdf::Error& e : errors) std::printf("error: %s\n", e.Message().c_str());
  const sdf::Model* model = root.Model();
  if (!errors.empty() || !model) return 1;
  double mass = 0.0;
  for (std::uint64_t i = 0; i < model->LinkCount(); ++i)
    mass += model->LinkByIndex(i)->Inertial().MassMatrix().Mass();
  std::printf("model %s links %llu joints %llu mass %.17g z %.17g\n", model->Name().c_str(),
              static_cast<unsigned long long>(model->LinkCount()),
              static_cast<unsigned long long>(model->JointCount()), mass, model->RawPose().Pos().Z());
  for (std::uint64_t i = 0; i < model->LinkCount(); ++i) {
    const sdf::Link* link = model->LinkByIndex(i);
    ignition::math::Pose3d pose;
    const sdf::Errors poseErrors = link->SemanticPose().Resolve(pose, "__model__");
    if (!poseErrors.empty()) return 1;
    std::printf("link %s mass %.17g z %.17g\n", link->Name().c_str(), link->Inertial().MassMatrix().Mass(),
                pose.Pos().Z());
  }
  for (std::uint64_t i = 0; i < model->JointCount(); ++i) {
    const sdf::Joint* joint = model->JointByIndex(i);
    const sdf::JointAxis* axis = joint->Axis(0);
    if (!axis) return 1;
    std::printf(
        "joint %s parent %s child %s axis %.17g %.17g %.17g lower %.17g upper %.17g effort %.17g velocity "
        "%.17g\n",
        joint->Name().c_str(), joint->ParentLinkName().c_str(), joint->ChildLinkName().c_str(),
        axis->Xyz().X(), axis->Xyz().Y(), axis->Xyz().Z(), axis->Lower(), axis->Upper(), axis->Effort(),
        axis->MaxVelocity());
  }
  return 0;
}
