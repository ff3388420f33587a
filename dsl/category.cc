#include <algorithm>
#include <cctype>
#include <map>
#include <string>
#include <vector>

#include "dsl/scene.h"

namespace f2s {

namespace {
// Head nouns of common furniture names, most specific compounds first.
const std::vector<std::pair<std::string, std::string>> kCompounds = {
    {"sofa_bed", "sofa"},      {"sofabed", "sofa"},       {"murphy_bed", "bed"},    {"day_bed", "bed"},
    {"tv_stand", "storage"},   {"media_console", "storage"}, {"night_stand", "table"}, {"nightstand", "table"},
    {"bedside_table", "table"}, {"floor_lamp", "lamp"},   {"curtain_rail", "curtain"}, {"filing_cabinet", "storage"},
    {"bean_bag", "chair"},     {"play_mat", "rug"},       {"changing_table", "table"}, {"folding_table", "table"},
};
const std::map<std::string, std::string> kWords = {
    {"bed", "bed"},          {"bunk", "bed"},         {"crib", "bed"},         {"cot", "bed"},
    {"mattress", "bed"},     {"futon", "sofa"},       {"sofa", "sofa"},        {"couch", "sofa"},
    {"loveseat", "sofa"},    {"settee", "sofa"},      {"sectional", "sofa"},   {"chair", "chair"},
    {"armchair", "chair"},   {"stool", "chair"},      {"seat", "chair"},       {"recliner", "chair"},
    {"bench", "chair"},      {"ottoman", "chair"},    {"pouf", "chair"},       {"rocker", "chair"},
    {"desk", "desk"},        {"workstation", "desk"}, {"table", "table"},      {"island", "counter"},
    {"counter", "counter"},  {"countertop", "counter"}, {"shelf", "storage"},   {"shelves", "storage"},
    {"shelving", "storage"}, {"bookcase", "storage"}, {"bookshelf", "storage"}, {"cabinet", "storage"},
    {"dresser", "storage"},  {"wardrobe", "storage"}, {"closet", "storage"},   {"drawer", "storage"},
    {"drawers", "storage"},  {"sideboard", "storage"}, {"credenza", "storage"}, {"chest", "storage"},
    {"console", "storage"},  {"rack", "storage"},     {"cupboard", "storage"}, {"pantry", "storage"},
    {"hutch", "storage"},    {"armoire", "storage"},  {"tv", "screen"},        {"television", "screen"},
    {"monitor", "screen"},   {"screen", "screen"},    {"projector", "screen"}, {"rug", "rug"},
    {"mat", "rug"},          {"carpet", "rug"},       {"lamp", "lamp"},        {"light", "lamp"},
    {"sconce", "lamp"},      {"chandelier", "lamp"},  {"pendant", "lamp"},     {"plant", "plant"},
    {"planter", "plant"},    {"curtain", "curtain"},  {"curtains", "curtain"}, {"blind", "curtain"},
    {"blinds", "curtain"},   {"drape", "curtain"},    {"drapes", "curtain"},   {"mirror", "mirror"},
    {"painting", "art"},     {"art", "art"},          {"poster", "art"},       {"frame", "art"},
    {"stove", "stove"},      {"range", "stove"},      {"cooktop", "stove"},    {"oven", "oven"},
    {"fireplace", "fireplace"}, {"heater", "heater"}, {"fridge", "appliance"}, {"refrigerator", "appliance"},
    {"dishwasher", "appliance"}, {"washer", "appliance"}, {"dryer", "appliance"}, {"sink", "sink"},
    {"piano", "instrument"}, {"easel", "easel"},      {"vanity", "table"},     {"crate", "storage"},
    {"basket", "storage"},   {"bin", "storage"},      {"trunk", "storage"},
};
}  // namespace

std::string InferCategory(const std::string& name) {
  std::string n;
  for (char c : name) n += char(std::tolower(static_cast<unsigned char>(c)));
  std::replace(n.begin(), n.end(), '-', '_');
  std::replace(n.begin(), n.end(), ' ', '_');
  for (const auto& [compound, cat] : kCompounds)
    if (n.find(compound) != std::string::npos) return cat;
  std::vector<std::string> tokens;
  std::string cur;
  for (char c : n) {
    if (std::isalpha(static_cast<unsigned char>(c))) cur += c;
    else if (!cur.empty()) { tokens.push_back(cur); cur.clear(); }
  }
  if (!cur.empty()) tokens.push_back(cur);
  // The head noun is usually last ("coffee_table", "desk_lamp").
  for (auto it = tokens.rbegin(); it != tokens.rend(); ++it) {
    auto f = kWords.find(*it);
    if (f != kWords.end()) return f->second;
  }
  return "other";
}

}  // namespace f2s
