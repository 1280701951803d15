// The planar leg of a robot model, for the kinematics library (Locus and Ellipse gaits), and two
// small helpers those gaits share.
#pragma once

#include "leggen/kinematics/planar_leg.h"
#include "leggen/robot/robot_model.h"

namespace leggen {

/// The geometry every leg of `model` shares (all legs of a robot are alike): thigh and
/// shin lengths (m), hip and knee limits (rad) and, for 3-joint legs, the paw's height (m) and the
/// ankle's limits. The result is a valid geometry (isValidGeometry) for any built model.
PlanarLegGeometry makeLegGeometry(const RobotModel& model);

/// Where the gaits' first inverse-kinematics solve starts: the rest pose's hip (0, clamped into
/// the limits) with the knee at the middle of its range. The rest pose itself, a straight leg, is
/// singular (no joint moves the endpoint along the leg) and lies between the two knee branches;
/// starting from the middle of the knee's range puts the solve on the branch with the larger
/// range (for the paper robots, knee [−90°, 15°], the backward-bent knee at −37.5°), and the
/// warm starts keep it there.
LegAngles ikStartPose(const PlanarLegGeometry& geometry);

/// A length (m) rounded to the nanometre, for gene bounds: they then print as they read (0.03,
/// not 0.030000000000000002; 0, not −1.4e−17) and move by far less than the IK's tolerance.
double roundToNanometre(double metres);

}  // namespace leggen
