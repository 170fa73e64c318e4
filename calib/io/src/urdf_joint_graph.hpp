// A look at a URDF's joints before urdfdom builds its tree of them.
#pragma once

#include <string>

namespace poecal {

/// An InputError when the joints' parent -> child links form a loop (a link
/// its own parent included), naming a link on it. urdfdom links such a tree
/// and, finding then no single root, returns nothing and loses what it built
/// (a leak the fuzz_urdf target found). Text that is not a URDF is left to urdfdom.
void check_joint_graph(const std::string& xml, const std::string& source);

}  // namespace poecal
