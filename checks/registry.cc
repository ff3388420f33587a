// Maps a constraint kind to its exact check.
#include <map>
#include <string>

#include "checks/checks.h"

namespace f2s {

CheckFn FindCheck(const std::string& kind) {
  static const std::map<std::string, CheckFn> k = {
      {"inside_room", CheckInsideRoom},
      {"no_overlap", CheckNoOverlap},
      {"supported", CheckSupported},
      {"against_wall", CheckAgainstWall},
      {"wall_mount_solid", CheckWallMountSolid},
      {"door_swing_clear", CheckDoorSwingClear},
      {"door_approach_clear", CheckDoorApproachClear},
      {"threshold_clear", CheckThresholdClear},
      {"window_clear", CheckWindowClear},
      {"use_face_open", CheckUseFaceOpen},
      {"path_clearance", CheckPathClearance},
      {"sightline", CheckSightline},
      {"reachable", CheckReachable},
      {"navigable", CheckNavigable},
      {"clearance_zone", CheckClearanceZone},
      {"near", CheckNear},
      {"facing", CheckFacing},
      {"aligned", CheckAligned},
      {"cluster_coherent", CheckClusterCoherent},
      {"size_ratio", CheckSizeRatio},
      {"visual_balance", CheckVisualBalance},
      {"reach", CheckReach},
      {"body_fit", CheckBodyFit},
      {"viewing", CheckViewing},
      {"zone_free", CheckZoneFree},
      {"zone_separation", CheckZoneSeparation},
      {"workflow", CheckWorkflow},
      {"daylight", CheckDaylight},
      {"glare", CheckGlare},
      {"acoustic_separation", CheckAcousticSeparation},
      {"heat_clearance", CheckHeatClearance},
  };
  auto it = k.find(kind);
  return it == k.end() ? nullptr : it->second;
}

}  // namespace f2s
