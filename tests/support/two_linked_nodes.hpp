#pragma once
// The smallest network with a link: nodes a and b (T800-20) joined by one 20 Mbit/s link from
// a's link 0 to b's link `b_link`, as the probe, trace and frame tests use it.
#include <string>
#include <utility>

#include "emulator/net/topology.hpp"

namespace t800emu::test {

inline net::Topology two_linked_nodes(std::string file, int b_link = 0) {
  net::Topology t;
  t.file = std::move(file);
  for (const char* n : {"a", "b"}) {
    net::NodeSpec node;
    node.name = n;
    t.nodes.push_back(node);
  }
  net::ConnectSpec c;
  c.from = {"a", 0};
  c.to = {"b", b_link};
  c.mbit_per_s = 20;
  t.connects.push_back(c);
  return t;
}

}  // namespace t800emu::test
