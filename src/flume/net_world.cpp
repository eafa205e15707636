// the world side of net.h, apart from its pure placement: the fuzz build reads scenarios
// without the engine.
#include "engine/world.h"
#include "flume/net.h"

namespace talus::flume {

Index add_net(World& world, const PlacedNet& net, Index node_shape, Index first_wire) {
  const Index first_anchor = static_cast<Index>(world.state().links.anchor_position.size());
  Index first_body = 0;
  for (size_t k = 0; k < net.position.size(); ++k) {
    BodyPose pose;
    pose.position = net.position[k];
    const Index id =
        world.add_node(node_shape, net.node_diameter, net.mass[k], net.young_modulus, pose);
    if (k == 0) first_body = id;
  }
  for (const Vec3& x : net.anchor) world.add_anchor(x);
  for (const NetAnchorLink& l : net.links) {
    if (l.to_anchor)
      world.add_anchor_link(first_body + l.node, first_anchor + l.other, first_wire + l.wire,
                            l.rest_length);
    else
      world.add_link(first_body + l.node, first_body + l.other, first_wire + l.wire, l.rest_length);
  }
  return first_body;
}

}  // namespace talus::flume
