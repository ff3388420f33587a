#pragma once
// The paper's evaluation tools (Table 1 and the appendix "Evaluation
// Tools"), each with the paper's name, arguments and return shape, as JSON
// in and JSON out, computed by the same exact geometry as the checks. The
// LLM repair policy offers them to the model; `f2s tool` runs one.
//
//   boundary_check(obj) -> bool            bbox_collision(a, b) -> overlap %
//   contact_check(obj) -> bool             wall_angle_check(obj) -> degrees
//   object_exist(name) -> bool             object_info(name) -> {dimensions, location, facing}
//   size_ratio(obj) -> %                   pathfinding(start, end[, width]) -> [[x, z], ...] | null
//   path_width(path) -> {min_width, bottleneck}
//   articulation_zone(obj) -> m            chair_clearance(chair[, table]) -> {front_clearance, rear_clearance}
//   free_floor_area(zone) -> m2            total_path_length(sequence) -> m
//   window_obs_ratio(window[, radius]) -> [{id, blocking_ratio}]
//   screen_window_info(screen, window) -> {angle, distance}
//   zone_distance(a, b) -> m               vent_obs_ratio(vent[, radius]) -> [{id, blocking_ratio}]
//   distance_check(obj, heat_source[, min_distance]) -> bool
//   inbetween_check(a, b[, height]) -> {status, blocker_id}   (numeric version of the LLM tool)
//   reach_check(obj[, persona]) -> reachable | too_high | too_low (numeric version)
//
// Objects, zones, windows and points are selectors (docs/format.md §7).
#include <string>
#include <vector>

#include "checks/check_context.h"
#include "dsl/json_view.h"

namespace f2s {

std::vector<std::string> PaperToolNames();
// Throws InputError (file "tool", pointer "/<arg>") for missing or bad arguments.
Json RunPaperTool(const std::string& name, const Json& args, const CheckContext& ctx);

}  // namespace f2s
