#pragma once
// The constraint file (`function2scene/constraints@1`): personas resolved
// against the anthropometric table, activities, modes, clusters, zones and
// constraints with every persona reference resolved to a number.
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dsl/json_view.h"
#include "dsl/persona_table.h"
#include "dsl/selector.h"

namespace f2s {

struct Persona {
  std::string id;
  std::string body = "adult";
  std::string mobility = "none";
  double height_m = 0;  // 0: not given
  std::map<std::string, ParamValue> params;  // resolved, overrides applied
};

struct Activity {
  std::string id;
  std::vector<std::string> personas;
  std::vector<std::string> objects;
  std::vector<Selector> sequence;
  std::vector<std::string> modes;
};

struct Mode {
  std::string id;
  std::map<std::string, std::string> states;  // item -> state
  std::vector<std::string> moves;             // items with a pose of their own here
  bool implicit = false;                      // the file declared no modes
};

struct Cluster {
  std::string id;
  std::string anchor;
  std::vector<std::string> members;  // besides the anchor
};

struct Zone {
  std::string id;
  std::string cluster;
  std::string anchor;         // the cluster's anchor unless given
  double width = 1.0, depth = 1.0;
  double max_distance = 1.0;
  std::vector<std::string> modes;  // empty: every mode
};

struct Constraint {
  std::string id;
  std::string criterion;
  int tier = 1;
  std::string kind;
  std::vector<std::string> modes;  // empty: every mode
  double weight = 1;
  std::string rule, if_fail;
  bool optional = false;
  std::string activity;
  std::string pointer;  // JSON pointer in the file, for messages

  // Resolved parameters by name (see constraint_kinds.h for each kind's).
  std::map<std::string, double> numbers;
  std::map<std::string, ParamValue> ranges;
  std::map<std::string, std::vector<Selector>> selectors;
  std::map<std::string, std::string> strings;  // strings and enums
  std::map<std::string, bool> flags;
  std::vector<std::pair<std::string, std::string>> allow_pairs;
  std::map<std::string, std::pair<double, double>> sizes;
  std::map<std::string, std::string> sources;  // param -> "persona:owner.x" when referenced
  Json raw;                                    // the entry as written

  double Num(const std::string& key) const;    // asserts presence
  bool HasNum(const std::string& key) const { return numbers.count(key) > 0; }
  double NumOr(const std::string& key, double absent) const { return HasNum(key) ? Num(key) : absent; }
  const std::vector<Selector>& Sel(const std::string& key) const;
  bool HasSel(const std::string& key) const { return selectors.count(key) > 0; }
  std::string Str(const std::string& key, const std::string& def = "") const;
  bool Flag(const std::string& key) const;
  bool InMode(const std::string& mode) const;
  // cluster_coherent's clusters: `cluster`, then every `cluster:<id>` of
  // `targets` (a selector or a list, as everywhere), each once.
  std::vector<std::string> ClusterIds() const;
};

struct ConstraintSet {
  std::string file;
  std::optional<std::string> scene_path;  // resolved relative to the file
  std::vector<Persona> personas;
  std::vector<Activity> activities;
  std::vector<Mode> modes;  // never empty: a file without modes has one implicit mode "default"
  std::vector<Cluster> clusters;
  std::vector<Zone> zones;
  std::vector<Constraint> constraints;
  Json raw;
  // What the parser ignored, each "file: at /pointer: why" (a free-text key
  // in a constraint); the commands print them on stderr.
  std::vector<std::string> warnings;

  const Persona* FindPersona(const std::string& id) const;
  const Activity* FindActivity(const std::string& id) const;
  const Mode* FindMode(const std::string& id) const;
  const Cluster* FindCluster(const std::string& id) const;
  const Zone* FindZone(const std::string& id) const;
};

}  // namespace f2s
