#pragma once
// The exact check of every numeric kind (../shared/spec/constraints.md).
// Each returns one result for the constraint in the context's mode.
#include "checks/check_context.h"
#include "checks/check_result.h"

namespace f2s {

using CheckFn = CheckResult (*)(const Constraint&, const CheckContext&);
// nullptr for judged kinds (llm_check, vlm_check).
CheckFn FindCheck(const std::string& kind);

// spatial_checks.cc
CheckResult CheckInsideRoom(const Constraint&, const CheckContext&);
CheckResult CheckNoOverlap(const Constraint&, const CheckContext&);
CheckResult CheckSupported(const Constraint&, const CheckContext&);
CheckResult CheckAgainstWall(const Constraint&, const CheckContext&);
CheckResult CheckWallMountSolid(const Constraint&, const CheckContext&);
CheckResult CheckSizeRatio(const Constraint&, const CheckContext&);
CheckResult CheckVisualBalance(const Constraint&, const CheckContext&);
// relation_checks.cc
CheckResult CheckNear(const Constraint&, const CheckContext&);
CheckResult CheckFacing(const Constraint&, const CheckContext&);
CheckResult CheckAligned(const Constraint&, const CheckContext&);
CheckResult CheckClusterCoherent(const Constraint&, const CheckContext&);
// opening_checks.cc
CheckResult CheckDoorSwingClear(const Constraint&, const CheckContext&);
CheckResult CheckDoorApproachClear(const Constraint&, const CheckContext&);
CheckResult CheckThresholdClear(const Constraint&, const CheckContext&);
CheckResult CheckWindowClear(const Constraint&, const CheckContext&);
// circulation_checks.cc
CheckResult CheckPathClearance(const Constraint&, const CheckContext&);
CheckResult CheckSightline(const Constraint&, const CheckContext&);
CheckResult CheckReachable(const Constraint&, const CheckContext&);
CheckResult CheckNavigable(const Constraint&, const CheckContext&);
CheckResult CheckClearanceZone(const Constraint&, const CheckContext&);
CheckResult CheckUseFaceOpen(const Constraint&, const CheckContext&);
// zone_checks.cc
CheckResult CheckZoneFree(const Constraint&, const CheckContext&);
CheckResult CheckZoneSeparation(const Constraint&, const CheckContext&);
CheckResult CheckWorkflow(const Constraint&, const CheckContext&);
// ergonomic_checks.cc
CheckResult CheckReach(const Constraint&, const CheckContext&);
CheckResult CheckBodyFit(const Constraint&, const CheckContext&);
CheckResult CheckViewing(const Constraint&, const CheckContext&);
// environment_checks.cc
CheckResult CheckDaylight(const Constraint&, const CheckContext&);
CheckResult CheckGlare(const Constraint&, const CheckContext&);
CheckResult CheckAcousticSeparation(const Constraint&, const CheckContext&);
CheckResult CheckHeatClearance(const Constraint&, const CheckContext&);

// Shared measures.
// Penetration depth of two footprints when their height ranges overlap
// (<= 0 when apart); a wall-mounted TV above a console does not collide.
double ItemPenetration(const ItemGeom& a, const ItemGeom& b);

// An allowed no_overlap pair (i, j) (a chair the file lets tuck under its
// desk), tucked: the smaller footprint may go in at most `ratio` of its own
// smaller side (ratio >= 1: any depth), and must stay clear (3-D) of the
// items standing on the other (a chair pushed through the desk's monitors).
// Each fault: the tucked item, what it goes too far into, and by how much
// (metres; > 0 fails).
struct TuckFault {
  int tucked, other;
  double excess;
};
std::vector<TuckFault> TuckFaults(int i, int j, double ratio, const CheckContext& ctx);
// Edge distance between two shapes (points are 1-vertex shapes).
double ShapeDistance(const std::vector<Vec2>& a, const std::vector<Vec2>& b);

}  // namespace f2s
