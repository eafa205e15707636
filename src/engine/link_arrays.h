#pragma once
// the links of a world (a net's wires), structure of arrays: each joins body a to body b, or
// body a to a fixed anchor point (how a net is clamped: no fixed bodies). bodies by storage
// index (a spatial sort remaps them, links.h); every sum over links runs in link order, which
// no sort changes.
#include <cstdint>
#include <vector>

#include "engine/vec.h"

namespace talus {

struct LinkArrays {                     // shape: (n_links)
  std::vector<std::uint32_t> a;         // body storage index
  std::vector<std::uint32_t> b;         // body storage index, or anchor index when to_anchor
  std::vector<std::uint8_t> to_anchor;  // 1: end b is anchor b
  std::vector<std::uint32_t> wire;      // index into Model::wires (and the wire table)
  std::vector<double> rest_length;      // unit: m
  std::vector<double> force_area;       // unit: m^2, the link's force per stress (wire_law.h)
  std::vector<double> plastic_strain;   // unit: 1, the unloading line's zero (wire_law.h)
  std::vector<double> largest_strain;   // unit: 1, the largest strain reached
  std::vector<std::uint8_t> broken;     // 1 once broken: no force from then on
  std::vector<double> tension;          // unit: N, at the last step (0 slack or broken)
  std::vector<Vec3> anchor_position;    // shape: (n_anchors), unit: m
  std::vector<Vec3> anchor_force;       // shape: (n_anchors), unit: N, the links' pull on each
                                        // anchor at the last step (its reaction is minus it)
  double broken_energy = 0;             // unit: J, the elastic energy of wires as they broke

  // derived from the lists above, remade when stale (a link added, a sort, a restore); not
  // saved. per body with links and per anchor, its entries in link order.
  std::vector<Vec3> pull;                   // per link, unit: N, the force on end a
  std::vector<double> released;             // per link, unit: J, the energy freed at a break
  std::vector<std::uint32_t> linked_body;   // bodies with links, ascending storage index
  std::vector<std::uint32_t> body_begin;    // (n_linked_bodies + 1) into body_entry
  std::vector<std::uint32_t> body_entry;    // link index
  std::vector<double> body_sign;            // +1: the body is end a, -1: end b
  std::vector<std::uint32_t> anchor_begin;  // (n_anchors + 1) into anchor_entry
  std::vector<std::uint32_t> anchor_entry;  // link index
  bool incidence_stale = true;

  size_t size() const { return a.size(); }
};

// every saved array (the checkpoint's), as for_each_body_array: the derived ones are not.
template <class Links, class F>
void for_each_link_array(Links& l, F&& f) {
  f(l.a), f(l.b), f(l.to_anchor), f(l.wire), f(l.rest_length), f(l.force_area);
  f(l.plastic_strain), f(l.largest_strain), f(l.broken), f(l.tension), f(l.anchor_position);
  f(l.anchor_force);
}

}  // namespace talus
