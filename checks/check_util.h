#pragma once
// Shared pieces of the exact checks: starting and finishing a result,
// resolving selectors to items, points and path ends, zone geometry.
#include <set>
#include <string>
#include <vector>

#include "checks/check_context.h"
#include "checks/check_result.h"

namespace f2s {

// "Free" means a penetration of at most this much (0.1 mm).
constexpr double kContactTolerance = 1e-4;

CheckResult BeginResult(const Constraint& c, const CheckContext& ctx);
// Sets measured, threshold, relation, margin and status.
void FinishAtMost(CheckResult* r, double measured, double threshold, double tol = kContactTolerance);
void FinishAtLeast(CheckResult* r, double measured, double threshold, double tol = kContactTolerance);
void FinishWithin(CheckResult* r, double measured, double lo, double hi, double tol = kContactTolerance);
void AddOffender(CheckResult* r, const std::string& name);

std::vector<int> TargetItems(const Constraint& c, const std::string& key, const CheckContext& ctx,
                             const std::string& default_selector = "all");

// Whether a `no_overlap` counts the pair (i, j), or item i against a
// radiator (j < 0): rugs and on: items are exempt, unless `on_items` counts
// an on: item (never a rug, and never within one support stack, whose
// relative places the solver keeps as the input has them). The check and
// the solver's terms share it.
bool OverlapCounted(int i, int j, bool on_items, const CheckContext& ctx);

// A selector as one point: an item's footprint centre, a door's approach
// point 0.5 m inside, a window's centre on the inner face, a zone's centre.
bool SelectorPoint(const Selector& s, const CheckContext& ctx, Vec2* out);
// Whether item `i` can block the sightline `c` from a to b at its
// `height_m`: not an end (`end_roots`: the ends' support roots) nor on
// one, not a rug, spanning that height, and not a curtain
// within 0.3 m of a window end (a view of a window looks past its own
// curtain, drawn open, as window_clear and wall_mount_solid exempt it).
bool CanBlockSightline(const Constraint& c, const CheckContext& ctx, int i, const Vec2& a, const Vec2& b,
                       const std::vector<int>& end_roots);
// A selector as a path end for a disc of diameter `width` (spec: door
// segment across the width at depth w/2 + 1 cm; an item's access side at
// depth max(0.3, w/2 + 1 cm); a zone within 0.3 m of its geometry).
PathEnd SelectorPathEnd(const Selector& s, const CheckContext& ctx, double width);
// Several selectors as one path end (reaching any of them is reaching it).
PathEnd CombinedEnd(const std::vector<Selector>& sels, const CheckContext& ctx, double width);
// The access segments of an item (front; axial: front and back; symmetric: all sides).
PathEnd ItemAccessEnd(int item, const CheckContext& ctx, double depth);
// The sides an item is used from, as path-end segments at `depth`: the
// front of items used from their front (sofas, storage, desks, counters,
// appliances...), every side of seats, beds, tables and everything else
// (a dining chair is reached from behind, a bed from either long side).
PathEnd ItemUseSideEnd(int item, const CheckContext& ctx, double depth);
// The path end a `reachable` constraint starts from: its `from`, else the
// scene's main door (the first door when none is marked), else nothing.
PathEnd ReachOrigin(const Constraint& c, const CheckContext& ctx, double width);
// Front-face midpoint of an item (the workflow access point).
Vec2 ItemAccessPoint(int item, const CheckContext& ctx);

// Zone geometry: the convex hull of its cluster's footprints in this mode.
std::vector<Vec2> ZoneHull(const Zone& z, const CheckContext& ctx);
// A selector's footprint polygon (item, zone hull); empty for points.
std::vector<std::vector<Vec2>> SelectorShapes(const Selector& s, const CheckContext& ctx);

std::string Fmt(double v, int precision = 3);

}  // namespace f2s
