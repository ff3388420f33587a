#include "solver/chat_transcript.h"

#include <array>
#include <cstdint>
#include <fstream>
#include <sstream>

#include "dsl/input_error.h"
#include "dsl/scene_io.h"

namespace f2s {

namespace {

// SHA-256 (FIPS 180-4).
class Sha256 {
 public:
  void Update(const std::string& data) {
    for (unsigned char c : data) {
      block_[fill_++] = c;
      if (fill_ == 64) {
        Compress();
        fill_ = 0;
      }
      bits_ += 8;
    }
  }
  std::string HexDigest() {
    uint64_t bits = bits_;
    block_[fill_++] = 0x80;
    if (fill_ > 56) {
      while (fill_ < 64) block_[fill_++] = 0;
      Compress();
      fill_ = 0;
    }
    while (fill_ < 56) block_[fill_++] = 0;
    for (int i = 7; i >= 0; --i) block_[fill_++] = uint8_t(bits >> (8 * i));
    Compress();
    static const char* hex = "0123456789abcdef";
    std::string out;
    for (uint32_t v : h_)
      for (int i = 7; i >= 0; --i) out.push_back(hex[(v >> (4 * i)) & 0xF]);
    return out;
  }

 private:
  static uint32_t Rot(uint32_t x, int n) { return (x >> n) | (x << (32 - n)); }
  void Compress() {
    static const uint32_t k[64] = {
        0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5,
        0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174,
        0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da,
        0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967,
        0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
        0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070,
        0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
        0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2};
    uint32_t w[64];
    for (int i = 0; i < 16; ++i)
      w[i] = uint32_t(block_[4 * i]) << 24 | uint32_t(block_[4 * i + 1]) << 16 | uint32_t(block_[4 * i + 2]) << 8 |
             uint32_t(block_[4 * i + 3]);
    for (int i = 16; i < 64; ++i) {
      uint32_t s0 = Rot(w[i - 15], 7) ^ Rot(w[i - 15], 18) ^ (w[i - 15] >> 3);
      uint32_t s1 = Rot(w[i - 2], 17) ^ Rot(w[i - 2], 19) ^ (w[i - 2] >> 10);
      w[i] = w[i - 16] + s0 + w[i - 7] + s1;
    }
    uint32_t a = h_[0], b = h_[1], c = h_[2], d = h_[3], e = h_[4], f = h_[5], g = h_[6], h = h_[7];
    for (int i = 0; i < 64; ++i) {
      uint32_t t1 = h + (Rot(e, 6) ^ Rot(e, 11) ^ Rot(e, 25)) + ((e & f) ^ (~e & g)) + k[i] + w[i];
      uint32_t t2 = (Rot(a, 2) ^ Rot(a, 13) ^ Rot(a, 22)) + ((a & b) ^ (a & c) ^ (b & c));
      h = g; g = f; f = e; e = d + t1; d = c; c = b; b = a; a = t1 + t2;
    }
    h_[0] += a; h_[1] += b; h_[2] += c; h_[3] += d; h_[4] += e; h_[5] += f; h_[6] += g; h_[7] += h;
  }
  std::array<uint32_t, 8> h_ = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a,
                                0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
  std::array<uint8_t, 64> block_{};
  int fill_ = 0;
  uint64_t bits_ = 0;
};

llm::ChatResponse FromRecord(const Json& rec) {
  llm::ChatResponse r;
  r.content = rec.value("answer", "");
  r.finish_reason = rec.value("finish_reason", "stop");
  r.model = rec.value("model", "");
  r.prompt_tokens = rec.value("prompt_tokens", 0LL);
  r.completion_tokens = rec.value("completion_tokens", 0LL);
  r.attempts = 0;
  return r;
}

}  // namespace

std::string Sha256Hex(const std::string& bytes) {
  Sha256 s;
  s.Update(bytes);
  return s.HexDigest();
}

std::string RequestDigest(const llm::ChatRequest& request) {
  Json messages = Json::array();
  for (const auto& m : request.messages) {
    Json parts = Json::array();
    for (const auto& p : m.parts)
      parts.push_back(p.is_image ? Json{{"image_sha256", Sha256Hex(p.image_bytes)}, {"mime", p.mime}} : Json{{"text", p.text}});
    messages.push_back({{"role", m.role}, {"parts", parts}});
  }
  Json canon = {{"messages", messages}, {"schema_name", request.schema_name}};
  if (request.json_schema) canon["schema"] = *request.json_schema;
  return "sha256:" + Sha256Hex(canon.dump(-1, ' ', false, Json::error_handler_t::replace));
}

llm::ChatResponse LiveChat::Chat(const llm::ChatRequest& request, const Json&) { return client_.Chat(request); }

ReplayChat::ReplayChat(const std::string& path) : path_(path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open the transcript");
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    Json rec;
    try {
      rec = Json::parse(line);
    } catch (const std::exception& e) {
      throw InputError(path, "line " + std::to_string(n), std::string("not JSON: ") + e.what());
    }
    if (!rec.is_object() || !rec.contains("digest") || !rec["digest"].is_string() || !rec.contains("answer") ||
        !rec["answer"].is_string())
      throw InputError(path, "line " + std::to_string(n), "a transcript record needs string fields \"digest\" and \"answer\"");
    by_digest_[rec["digest"].get<std::string>()].push_back(rec);
    ++records_;
  }
}

llm::ChatResponse ReplayChat::Chat(const llm::ChatRequest& request, const Json& context) {
  std::string d = RequestDigest(request);
  auto it = by_digest_.find(d);
  if (it == by_digest_.end() || it->second.empty())
    throw ReplayMiss(path_ + ": no recorded answer for request " + d + " (" + context.dump() +
                     "): the scene, the constraints or the prompt differ from the recorded run");
  Json rec = it->second.front();
  it->second.pop_front();
  ++used_;
  return FromRecord(rec);
}

llm::ChatResponse RecordingChat::Chat(const llm::ChatRequest& request, const Json& context) {
  llm::ChatResponse r = inner_.Chat(request, context);
  records_.push_back({{"format", "function2scene/llm-transcript@1"},
                      {"seq", int(records_.size()) + 1},
                      {"digest", RequestDigest(request)},
                      {"purpose", request.purpose},
                      {"context", context},
                      {"answer", r.content},
                      {"finish_reason", r.finish_reason},
                      {"model", r.model},
                      {"prompt_tokens", r.prompt_tokens},
                      {"completion_tokens", r.completion_tokens}});
  return r;
}

std::string RecordingChat::Jsonl() const {
  std::string out;
  for (const auto& r : records_) out += r.dump(-1, ' ', false, Json::error_handler_t::replace) + "\n";
  return out;
}

void RecordingChat::Write(const std::string& path) const { WriteFileAtomically(path, Jsonl()); }

}  // namespace f2s
