#pragma once
// Shared pieces of the render tests: a strict little XML parser (enough for
// what SvgCanvas writes: declaration, comments, elements, attributes,
// character data with entity references; it fails on anything malformed),
// queries over the tree, PNG decoding with cairo, and small test scenes.
#include <cairo.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "dsl/constraints_io.h"
#include "dsl/json_view.h"
#include "dsl/room.h"
#include "dsl/scene_io.h"

namespace f2s_render_test {

struct XmlNode {
  std::string name;
  std::map<std::string, std::string> attrs;
  std::vector<std::unique_ptr<XmlNode>> children;
  std::string text;  // character data directly inside

  std::string Attr(const std::string& k) const {
    auto it = attrs.find(k);
    return it == attrs.end() ? "" : it->second;
  }
  bool HasClass(const std::string& c) const {
    std::string cls = " " + Attr("class") + " ";
    return cls.find(" " + c + " ") != std::string::npos;
  }
  // Every descendant (and this node) for which `pred` holds.
  void Find(const std::function<bool(const XmlNode&)>& pred, std::vector<const XmlNode*>* out) const {
    if (pred(*this)) out->push_back(this);
    for (const auto& c : children) c->Find(pred, out);
  }
  std::vector<const XmlNode*> All(const std::string& element, const std::string& cls = "") const {
    std::vector<const XmlNode*> out;
    Find([&](const XmlNode& n) { return (element.empty() || n.name == element) && (cls.empty() || n.HasClass(cls)); }, &out);
    return out;
  }
  // All text below this node, concatenated.
  std::string AllText() const {
    std::string s = text;
    for (const auto& c : children) s += c->AllText();
    return s;
  }
};

class XmlParser {
 public:
  explicit XmlParser(const std::string& s) : s_(s) {}

  // The root element, or null with `error()` set.
  std::unique_ptr<XmlNode> Parse() {
    Skip();
    if (Starts("<?xml")) {
      size_t e = s_.find("?>", i_);
      if (e == std::string::npos) return Fail("unterminated XML declaration");
      i_ = e + 2;
    }
    SkipMisc();
    auto root = Element();
    if (!root) return nullptr;
    SkipMisc();
    if (i_ != s_.size()) return Fail("content after the root element");
    return root;
  }
  const std::string& error() const { return error_; }

 private:
  std::unique_ptr<XmlNode> Fail(const std::string& what) {
    if (error_.empty()) error_ = what + " at offset " + std::to_string(i_);
    return nullptr;
  }
  bool Starts(const char* p) const { return s_.compare(i_, std::char_traits<char>::length(p), p) == 0; }
  void Skip() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\n' || s_[i_] == '\t' || s_[i_] == '\r')) ++i_;
  }
  void SkipMisc() {
    for (;;) {
      Skip();
      if (Starts("<!--")) {
        size_t e = s_.find("-->", i_);
        if (e == std::string::npos) return;
        i_ = e + 3;
      } else {
        return;
      }
    }
  }
  static bool NameChar(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == ':' || c == '.';
  }
  std::string Name() {
    size_t b = i_;
    while (i_ < s_.size() && NameChar(s_[i_])) ++i_;
    return s_.substr(b, i_ - b);
  }
  // Character data with entity references decoded; false on a bad one.
  bool Decode(const std::string& raw, std::string* out) {
    for (size_t k = 0; k < raw.size(); ++k) {
      if (raw[k] == '<') return false;
      if (raw[k] != '&') { *out += raw[k]; continue; }
      size_t e = raw.find(';', k);
      if (e == std::string::npos) return false;
      std::string ent = raw.substr(k + 1, e - k - 1);
      if (ent == "amp") *out += '&';
      else if (ent == "lt") *out += '<';
      else if (ent == "gt") *out += '>';
      else if (ent == "quot") *out += '"';
      else if (ent == "apos") *out += '\'';
      else if (!ent.empty() && ent[0] == '#') *out += '?';
      else return false;
      k = e;
    }
    return true;
  }
  std::unique_ptr<XmlNode> Element() {
    if (i_ >= s_.size() || s_[i_] != '<') return Fail("expected an element");
    ++i_;
    auto n = std::make_unique<XmlNode>();
    n->name = Name();
    if (n->name.empty()) return Fail("empty element name");
    for (;;) {
      Skip();
      if (i_ >= s_.size()) return Fail("unterminated start tag <" + n->name);
      if (Starts("/>")) { i_ += 2; return n; }
      if (s_[i_] == '>') { ++i_; break; }
      std::string a = Name();
      if (a.empty()) return Fail("bad attribute in <" + n->name);
      Skip();
      if (i_ >= s_.size() || s_[i_] != '=') return Fail("attribute without '=' in <" + n->name);
      ++i_;
      Skip();
      if (i_ >= s_.size() || (s_[i_] != '"' && s_[i_] != '\'')) return Fail("unquoted attribute " + a);
      char q = s_[i_++];
      size_t e = s_.find(q, i_);
      if (e == std::string::npos) return Fail("unterminated attribute " + a);
      std::string v;
      if (!Decode(s_.substr(i_, e - i_), &v)) return Fail("bad character data in attribute " + a);
      if (n->attrs.count(a)) return Fail("duplicate attribute " + a);
      n->attrs[a] = v;
      i_ = e + 1;
    }
    for (;;) {
      size_t lt = s_.find('<', i_);
      if (lt == std::string::npos) return Fail("unterminated element <" + n->name);
      std::string t;
      if (!Decode(s_.substr(i_, lt - i_), &t)) return Fail("bad character data in <" + n->name);
      n->text += t;
      i_ = lt;
      if (Starts("<!--")) {
        size_t e = s_.find("-->", i_);
        if (e == std::string::npos) return Fail("unterminated comment");
        i_ = e + 3;
      } else if (Starts("</")) {
        i_ += 2;
        std::string close = Name();
        Skip();
        if (close != n->name) return Fail("</" + close + "> closes <" + n->name + ">");
        if (i_ >= s_.size() || s_[i_] != '>') return Fail("bad end tag");
        ++i_;
        return n;
      } else {
        auto c = Element();
        if (!c) return nullptr;
        n->children.push_back(std::move(c));
      }
    }
  }

  const std::string& s_;
  size_t i_ = 0;
  std::string error_;
};

// A decoded PNG: width, height and 0xAARRGGBB pixels (premultiplied, as cairo keeps them).
struct Image {
  int width = 0, height = 0;
  std::vector<uint32_t> pixels;
  uint32_t At(int x, int y) const { return pixels[size_t(y) * width + x]; }
};

inline bool DecodePng(const std::string& bytes, Image* out) {
  struct Reader {
    const std::string* s;
    size_t pos = 0;
  } r{&bytes};
  auto read = [](void* closure, unsigned char* data, unsigned int length) -> cairo_status_t {
    auto* rd = static_cast<Reader*>(closure);
    if (rd->pos + length > rd->s->size()) return CAIRO_STATUS_READ_ERROR;
    std::copy(rd->s->data() + rd->pos, rd->s->data() + rd->pos + length, data);
    rd->pos += length;
    return CAIRO_STATUS_SUCCESS;
  };
  cairo_surface_t* s = cairo_image_surface_create_from_png_stream(read, &r);
  if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(s);
    return false;
  }
  cairo_surface_flush(s);
  // Whatever the PNG's format, copy it into ARGB32 to read pixels uniformly.
  int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
  cairo_surface_t* argb = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
  cairo_t* cr = cairo_create(argb);
  cairo_set_source_surface(cr, s, 0, 0);
  cairo_paint(cr);
  cairo_destroy(cr);
  cairo_surface_flush(argb);
  out->width = w;
  out->height = h;
  out->pixels.resize(size_t(w) * h);
  const unsigned char* data = cairo_image_surface_get_data(argb);
  int stride = cairo_image_surface_get_stride(argb);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) out->pixels[size_t(y) * w + x] = *reinterpret_cast<const uint32_t*>(data + y * stride + 4 * x);
  cairo_surface_destroy(argb);
  cairo_surface_destroy(s);
  return true;
}

inline int R(uint32_t p) { return (p >> 16) & 255; }
inline int G(uint32_t p) { return (p >> 8) & 255; }
inline int B(uint32_t p) { return p & 255; }

// Pixels in [x0, x1) x [y0, y1) with some channel below `level` (ink on a
// white or near-white page).
inline size_t InkPixels(const Image& im, int x0, int y0, int x1, int y1, int level = 235) {
  size_t n = 0;
  for (int y = std::max(0, y0); y < std::min(im.height, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(im.width, x1); ++x) {
      uint32_t p = im.At(x, y);
      if (R(p) < level || G(p) < level || B(p) < level) ++n;
    }
  return n;
}

inline std::string SourceDir() {
  const char* d = std::getenv("F2S_SOURCE_DIR");
  return d && *d ? std::string(d) : std::string(".");
}

// A 4 x 3 m room (x in [-2, 2], z in [-1.5, 1.5]) with a hinged door on the
// south wall, a window on the north wall and a radiator beside the desk.
inline f2s::Json TestRoomStructure() {
  using f2s::Json;
  return Json::parse(R"([
    {"name": "floor", "location": [0, 0, 0], "dimensions": [4.0, 0, 3.0]},
    {"name": "ceiling", "location": [0, 2.5, 0], "dimensions": [4.0, 0, 3.0]},
    {"name": "wall_n", "location": [0, 1.25, -1.55], "dimensions": [4.2, 2.5, 0.1], "facing": 180},
    {"name": "wall_e", "location": [2.05, 1.25, 0], "dimensions": [3.2, 2.5, 0.1], "facing": 270},
    {"name": "wall_s", "location": [0, 1.25, 1.55], "dimensions": [4.2, 2.5, 0.1], "facing": 0},
    {"name": "wall_w", "location": [-2.05, 1.25, 0], "dimensions": [3.2, 2.5, 0.1], "facing": 90},
    {"name": "door_main", "type": "door", "location": [1.2, 1.05, 1.55], "dimensions": [0.9, 2.1, 0.05],
     "facing": 0, "hinge": "right", "main": true},
    {"name": "window_n", "type": "window", "location": [-0.5, 1.5, -1.55], "dimensions": [1.2, 1.0, 0.05], "facing": 180},
    {"name": "radiator_n", "type": "radiator", "location": [0.3, 0.35, -1.45], "dimensions": [0.8, 0.5, 0.1], "facing": 180}
  ])");
}

// The furniture of the test scene: a desk with its chair, a sofa bed, a
// box by the door (out of the way) and a lamp whose name needs escaping.
inline f2s::Json TestFurniture() {
  return f2s::Json::parse(R"([
    {"name": "desk", "orientation": "directional", "location": [-1.2, 0.375, -1.15], "dimensions": [1.2, 0.75, 0.6], "facing": 180},
    {"name": "chair", "orientation": "directional", "location": [-1.2, 0.45, -0.55], "dimensions": [0.55, 0.9, 0.55], "facing": 0},
    {"name": "sofa", "orientation": "directional", "location": [1.5, 0.4, -0.3], "dimensions": [1.6, 0.8, 0.85], "facing": 270,
     "category": "sofa", "color": "#5B7DB1",
     "states": {"deployed": {"dimensions": [1.6, 0.45, 1.9], "offset": [0, 0, 0.5]}}},
    {"name": "lamp <&> \"x\"", "orientation": "symmetric", "location": [-1.7, 0.7, 1.2], "dimensions": [0.3, 1.4, 0.3], "facing": 180},
    {"name": "box", "orientation": "axial", "location": [-0.2, 0.2, 1.2], "dimensions": [0.6, 0.4, 0.4], "facing": 90}
  ])");
}

// Two modes (the sofa bed deployed at night), a zone, an overlap check, a
// path from the door to the sofa, a clearance box behind the chair.
inline f2s::Json TestConstraints() {
  return f2s::Json::parse(R"({
    "format": "function2scene/constraints@1",
    "modes": [{"id": "day"}, {"id": "night", "states": {"sofa": "deployed"}}],
    "clusters": [{"id": "work", "anchor": "desk", "members": ["chair"]}],
    "zones": [{"id": "work_area", "cluster": "work", "size_m": [0.8, 0.8], "max_distance_m": 1.0}],
    "constraints": [
      {"id": "S1-overlap", "criterion": "S1", "kind": "no_overlap"},
      {"id": "E1-door-sofa", "criterion": "E1", "kind": "path_clearance", "from": "door:door_main", "to": "sofa",
       "min_width_m": 0.8},
      {"id": "E2-chair-back", "criterion": "E2", "kind": "clearance_zone", "targets": "chair", "side": "back",
       "depth_m": 0.6},
      {"id": "A1-work", "criterion": "A1", "kind": "zone_free", "targets": "zone:work_area"}
    ]
  })");
}

struct Case {
  f2s::Scene scene;
  f2s::RoomModel room;
  f2s::ConstraintSet set;
};

inline Case MakeCase(const f2s::Json& furniture = TestFurniture(), const f2s::Json& constraints = TestConstraints()) {
  Case c;
  c.scene = f2s::SceneFromJson(f2s::Json{{"room_structure", TestRoomStructure()}, {"furniture", furniture}}, "test.scene.json");
  c.room = f2s::BuildRoom(c.scene, "test.scene.json");
  c.set = f2s::ParseConstraints(constraints, "test.constraints.json");
  f2s::BindToScene(&c.set, c.scene);
  return c;
}

}  // namespace f2s_render_test
