#pragma once
// Embree's 8- and 16-wide packets (structures of arrays) by width, and one ray into one lane of them. The
// renderer's packets and the benchmark's raw packets are both built and traced with these, so both hand
// Embree the same fields through the same call.
#include <embree3/rtcore.h>

namespace tt {

// The packet of W rays and hits (W = 8 or 16) and its rtcIntersect call.
template <int W>
struct PacketOf;
template <>
struct PacketOf<8> {
  using Type = RTCRayHit8;
  static void intersect(const int* valid, RTCScene s, RTCIntersectContext* c, Type* rh) {
    rtcIntersect8(valid, s, c, rh);
  }
};
template <>
struct PacketOf<16> {
  using Type = RTCRayHit16;
  static void intersect(const int* valid, RTCScene s, RTCIntersectContext* c, Type* rh) {
    rtcIntersect16(valid, s, c, rh);
  }
};
template <int W>
using Packet = typename PacketOf<W>::Type;

template <typename Packet>  // RTCRay4, RTCRay8 or RTCRay16
inline void set_packet_lane(Packet& packet, int lane, const RTCRay& r) {
  packet.org_x[lane] = r.org_x;
  packet.org_y[lane] = r.org_y;
  packet.org_z[lane] = r.org_z;
  packet.tnear[lane] = r.tnear;
  packet.dir_x[lane] = r.dir_x;
  packet.dir_y[lane] = r.dir_y;
  packet.dir_z[lane] = r.dir_z;
  packet.time[lane] = r.time;
  packet.tfar[lane] = r.tfar;
  packet.mask[lane] = r.mask;
  packet.id[lane] = r.id;
  packet.flags[lane] = r.flags;
}

}  // namespace tt
