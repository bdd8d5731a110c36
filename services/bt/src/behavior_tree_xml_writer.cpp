#include <fmt/format.h>
#include <tinyxml2.h>

#include <string>

#include "showme/bt/behavior_tree_xml.hpp"
#include "showme/bt/detail/control_nodes.hpp"
#include "showme/bt/detail/xml_vocabulary.hpp"
#include "showme/core/error.hpp"

namespace showme::bt {
namespace {

using namespace detail::xml_vocabulary;

// The same checks the loader makes, so that what is written is what can be read.
void check_node(const TreeNode& node, const NodeRegistry& registry) {
  if (detail::is_control_node(node.kind)) {
    if (!node.ports.empty()) {
      throw InvalidInputError(fmt::format("control node {} \"{}\" takes no ports, has '{}'", node.kind, node.name,
                                          node.ports.front().name));
    }
    if (node.children.empty()) {
      throw InvalidInputError(
          fmt::format("control node {} \"{}\" has no children (BT.CPP rejects it)", node.kind, node.name));
    }
    for (const auto& child : node.children) {
      check_node(child, registry);
    }
    return;
  }
  const auto* model = registry.find(node.kind);
  if (model == nullptr) {
    throw InvalidInputError(
        fmt::format("node {} is neither a built-in control node nor a registered action node", node.kind));
  }
  try {
    static_cast<void>(model->read(node));
  } catch (const InvalidInputError& error) {
    throw InvalidInputError(fmt::format("node \"{}\": {}", node.name, error.what()));
  }
}

tinyxml2::XMLElement* write_node(tinyxml2::XMLDocument& document, const TreeNode& node) {
  auto* element = document.NewElement(node.kind.c_str());
  if (!node.name.empty()) {
    element->SetAttribute(kNameAttribute, node.name.c_str());
  }
  for (const auto& port : node.ports) {
    element->SetAttribute(port.name.c_str(), port.value.c_str());
  }
  for (const auto& child : node.children) {
    element->InsertEndChild(write_node(document, child));
  }
  return element;
}

tinyxml2::XMLElement* write_nodes_model(tinyxml2::XMLDocument& document, const NodeRegistry& registry) {
  auto* nodes_model = document.NewElement(kTreeNodesModel);
  for (const auto& model : registry.models()) {
    auto* declaration = document.NewElement(kActionElement);
    declaration->SetAttribute(kIdAttribute, model.id.c_str());
    for (const auto& port : model.ports) {
      auto* port_element = document.NewElement(kInputPort);
      port_element->SetAttribute(kNameAttribute, port.name.c_str());
      port_element->SetAttribute(kTypeAttribute, std::string(port_type_name(port.type)).c_str());
      if (!port.required) port_element->SetAttribute(kDefaultAttribute, "");
      port_element->SetText(port.description.c_str());
      declaration->InsertEndChild(port_element);
    }
    nodes_model->InsertEndChild(declaration);
  }
  return nodes_model;
}

}  // namespace

std::string to_xml(const BehaviorTree& tree, const NodeRegistry& registry) {
  if (tree.id.empty()) {
    throw InvalidInputError("a Behavior Tree needs a non-empty ID");
  }
  try {
    check_node(tree.root, registry);
  } catch (const InvalidInputError& error) {
    throw InvalidInputError(fmt::format("Behavior Tree '{}': {}", tree.id, error.what()));
  }
  tinyxml2::XMLDocument document;
  document.InsertEndChild(document.NewDeclaration());
  auto* root = document.NewElement(kRootElement);
  root->SetAttribute(kFormatAttribute, kFormatVersion);
  root->SetAttribute(kMainTreeAttribute, tree.id.c_str());
  auto* behavior_tree = document.NewElement(kBehaviorTreeElement);
  behavior_tree->SetAttribute(kIdAttribute, tree.id.c_str());
  behavior_tree->InsertEndChild(write_node(document, tree.root));
  root->InsertEndChild(behavior_tree);
  root->InsertEndChild(write_nodes_model(document, registry));
  document.InsertEndChild(root);

  tinyxml2::XMLPrinter printer;
  document.Print(&printer);
  return printer.CStr();
}

}  // namespace showme::bt
