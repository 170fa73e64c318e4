#include "urdf_joint_graph.hpp"

#include "poecal/core/error.hpp"

#include <tinyxml.h>

#include <map>
#include <set>
#include <vector>

namespace poecal {

namespace {

/// The `link` attribute of the joint's <parent> or <child>, or nullptr.
const char* joint_link(const TiXmlElement& joint, const char* which) {
  const TiXmlElement* e = joint.FirstChildElement(which);
  return e ? e->Attribute("link") : nullptr;
}

}  // namespace

void check_joint_graph(const std::string& xml, const std::string& source) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  const TiXmlElement* robot = doc.Error() ? nullptr : doc.FirstChildElement("robot");
  if (!robot) return;
  std::map<std::string, std::vector<std::string>> children;
  std::map<std::string, int> parents;  // of every link a joint names
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const char *parent = joint_link(*j, "parent"), *child = joint_link(*j, "child");
    if (!parent || !child) continue;
    children[parent].push_back(child);
    parents[parent] += 0;
    ++parents[child];
  }
  // Kahn's order: links left with a parent once every top link is taken away lie on a loop or below one.
  std::vector<std::string> free;
  for (const auto& [link, n] : parents)
    if (n == 0) free.push_back(link);
  while (!free.empty()) {
    const std::string link = free.back();
    free.pop_back();
    for (const std::string& child : children[link])
      if (--parents[child] == 0) free.push_back(child);
  }
  // of the links left, one whose parents are all left too is on the loop, not below it: a parent
  // chain from any of them ends on the loop; the first in name order is named.
  std::set<std::string> left;
  for (const auto& [link, n] : parents)
    if (n > 0) left.insert(link);
  if (left.empty()) return;
  std::map<std::string, std::string> parent_of;
  for (const auto& [parent, list] : children)
    if (left.count(parent))
      for (const std::string& child : list) parent_of[child] = parent;
  std::string link = *left.begin();
  for (std::size_t step = 0; step < left.size(); ++step) link = parent_of.at(link);
  throw_input_error(source, 0, "", "the joints form a loop through link '{}'", link);
}

}  // namespace poecal
