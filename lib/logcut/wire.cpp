#include "logcut/wire.hpp"

#include <cstring>

namespace sslkit::logcut {
namespace {

struct Cursor {
  const unsigned char* p;
  const unsigned char* end;

  bool varint(std::uint64_t& v) {
    v = 0;
    for (int shift = 0; shift < 64 && p < end; shift += 7) {
      unsigned char b = *p++;
      v |= static_cast<std::uint64_t>(b & 0x7f) << shift;
      if (!(b & 0x80)) return true;
    }
    return false;
  }
  bool skip(std::size_t n) {
    if (static_cast<std::size_t>(end - p) < n) return false;
    p += n;
    return true;
  }
};

// Calls fn(field, wire_type, cursor_at_value) for each field; fn must consume
// the value for wire type 2 through the returned view. Returns false on malformed input.
template <typename Fn>
bool for_each_field(std::string_view bytes, Fn&& fn) {
  Cursor c{reinterpret_cast<const unsigned char*>(bytes.data()),
           reinterpret_cast<const unsigned char*>(bytes.data()) + bytes.size()};
  while (c.p < c.end) {
    std::uint64_t tag;
    if (!c.varint(tag)) return false;
    std::uint32_t field = static_cast<std::uint32_t>(tag >> 3);
    int wt = static_cast<int>(tag & 7);
    if (field == 0) return false;
    std::uint64_t v = 0;
    std::string_view sub;
    switch (wt) {
      case 0:
        if (!c.varint(v)) return false;
        break;
      case 1:
        if (c.end - c.p < 8) return false;
        std::memcpy(&v, c.p, 8);  // little-endian host (x86, ARM)
        c.p += 8;
        break;
      case 2: {
        std::uint64_t len;
        if (!c.varint(len) || len > static_cast<std::uint64_t>(c.end - c.p)) return false;
        sub = std::string_view(reinterpret_cast<const char*>(c.p), len);
        c.p += len;
        break;
      }
      case 5:
        if (!c.skip(4)) return false;
        break;
      default:
        return false;  // groups are not used by any SSL message
    }
    fn(field, wt, v, sub);
  }
  return true;
}

}  // namespace

VisionScan scan_vision(std::string_view payload, bool detection_fields) {
  VisionScan s;
  bool inner_ok = true;
  bool ok = for_each_field(payload, [&](std::uint32_t f, int wt, std::uint64_t, std::string_view sub) {
    if (wt != 2) return;
    if (f == 2) {
      s.has_geometry = true;
    } else if (f == 1) {
      s.has_detection = true;
      s.balls = 0;
      if (!detection_fields) return;
      inner_ok = inner_ok && for_each_field(sub, [&](std::uint32_t g, int gwt, std::uint64_t v, std::string_view) {
        if (g == 4 && gwt == 0) s.camera_id = static_cast<std::uint32_t>(v);
        else if (g == 2 && gwt == 1) std::memcpy(&s.t_capture, &v, 8);
        else if (g == 5 && gwt == 2) ++s.balls;
      });
    }
  });
  s.ok = ok && inner_ok;
  return s;
}

RefereeScan scan_referee(std::string_view payload) {
  RefereeScan s;
  bool inner_ok = true;
  bool ok = for_each_field(payload, [&](std::uint32_t f, int wt, std::uint64_t v, std::string_view sub) {
    if (wt == 0) {
      if (f == 2) {
        s.stage = static_cast<int>(v);
        s.has_stage = true;
      } else if (f == 4) {
        s.command = static_cast<int>(v);
        s.has_command = true;
      } else if (f == 5) {
        s.command_counter = static_cast<std::uint32_t>(v);
      }
    } else if (wt == 2 && (f == 7 || f == 8)) {
      std::string_view& name = f == 7 ? s.yellow_name : s.blue_name;
      std::uint32_t& score = f == 7 ? s.yellow_score : s.blue_score;
      inner_ok = inner_ok && for_each_field(sub, [&](std::uint32_t g, int gwt, std::uint64_t gv, std::string_view gs) {
        if (g == 1 && gwt == 2) name = gs;
        else if (g == 2 && gwt == 0) score = static_cast<std::uint32_t>(gv);
      });
    }
  });
  s.ok = ok && inner_ok && (s.has_command || s.has_stage);
  return s;
}

}  // namespace sslkit::logcut
