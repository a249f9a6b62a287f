#pragma once
// One ray into one lane of an Embree 8- or 16-wide packet (structure of arrays). The renderer's packets
// and the benchmark's raw packets fill their lanes with it, so both hand Embree the same fields.
#include <embree3/rtcore.h>

namespace tt {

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
