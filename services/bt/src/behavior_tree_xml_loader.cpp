#include <fmt/format.h>
#include <tinyxml2.h>

#include <algorithm>
#include <array>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "showme/bt/behavior_tree_xml.hpp"
#include "showme/bt/detail/control_nodes.hpp"
#include "showme/bt/detail/xml_vocabulary.hpp"
#include "showme/core/error.hpp"
#include "showme/core/text_file.hpp"

namespace showme::bt {
namespace {

using namespace detail::xml_vocabulary;
using tinyxml2::XMLElement;

// The node categories a BT.CPP v4 <TreeNodesModel> may declare.
constexpr std::array<std::string_view, 5> kDeclarationCategories = {"Action", "Condition", "Decorator", "Control",
                                                                    "SubTree"};
constexpr std::array<std::string_view, 3> kPortDirections = {"input_port", "output_port", "inout_port"};

template <std::size_t N>
bool contains(const std::array<std::string_view, N>& names, std::string_view name) {
  for (const auto candidate : names) {
    if (candidate == name) {
      return true;
    }
  }
  return false;
}

std::string join_ids(const NodeRegistry& registry) {
  std::string ids;
  for (const auto& model : registry.models()) {
    ids += ids.empty() ? "" : ", ";
    ids += model.id;
  }
  return ids;
}

// A custom node as the file's <TreeNodesModel> declares it.
struct Declaration {
  int line{0};
  std::string category;
  std::vector<std::string> ports;
};

class Loader {
 public:
  Loader(std::string_view source_name, const NodeRegistry& registry) : source_name_(source_name), registry_(registry) {}

  BehaviorTree load(std::string_view xml) {
    tinyxml2::XMLDocument document;
    document.Parse(xml.data(), xml.size());
    if (document.Error()) {
      throw error(document.ErrorLineNum(), fmt::format("not well-formed XML ({})", document.ErrorName()));
    }
    const auto* root = document.RootElement();
    if (root == nullptr) {
      throw error(1, "no XML element: expected <root BTCPP_format=\"4\">");
    }
    if (const auto* second = root->NextSiblingElement(); second != nullptr) {
      throw error(second, "a second top-level element; an XML document has one");
    }
    check_root(*root);

    std::vector<const XMLElement*> trees;
    std::vector<const XMLElement*> nodes_models;
    for (const auto* child = root->FirstChildElement(); child != nullptr; child = child->NextSiblingElement()) {
      const std::string_view name = child->Name();
      if (name == kBehaviorTreeElement) {
        trees.push_back(child);
      } else if (name == kTreeNodesModel) {
        nodes_models.push_back(child);
      } else {
        throw error(child, fmt::format("unexpected <{}> in <root>; showme reads only <{}> and <{}>", name,
                                       kBehaviorTreeElement, kTreeNodesModel));
      }
    }
    if (nodes_models.empty()) {
      throw error(root, fmt::format("no <{}>: it must declare every custom node", kTreeNodesModel));
    }
    if (nodes_models.size() > 1) {
      throw error(nodes_models[1], fmt::format("a second <{}> (the first is at line {}); exactly one is allowed",
                                               kTreeNodesModel, nodes_models[0]->GetLineNum()));
    }
    if (trees.empty()) {
      throw error(root, fmt::format("no <{}>", kBehaviorTreeElement));
    }
    if (trees.size() > 1) {
      throw error(trees[1], fmt::format("a second <{}>; showme's task files hold exactly one", kBehaviorTreeElement));
    }
    read_nodes_model(*nodes_models[0]);
    return read_tree(*root, *trees[0]);
  }

 private:
  [[nodiscard]] InvalidInputError error(int line, const std::string& problem) const {
    // tinyxml2 reports line 0 when it has none (an empty document): the file as a whole.
    return InvalidInputError(fmt::format("{}:{}: {}", source_name_, line > 0 ? line : 1, problem));
  }
  [[nodiscard]] InvalidInputError error(const XMLElement* element, const std::string& problem) const {
    return error(element->GetLineNum(), problem);
  }

  void check_root(const XMLElement& root) const {
    if (std::string_view(root.Name()) != kRootElement) {
      throw error(&root, fmt::format("the top-level element is <{}>, expected <{} {}=\"{}\">", root.Name(),
                                     kRootElement, kFormatAttribute, kFormatVersion));
    }
    const char* format = root.Attribute(kFormatAttribute);
    if (format == nullptr) {
      throw error(&root, fmt::format("<{}> has no {} attribute; expected {}=\"{}\"", kRootElement, kFormatAttribute,
                                     kFormatAttribute, kFormatVersion));
    }
    if (std::string_view(format) != kFormatVersion) {
      throw error(&root, fmt::format("{}=\"{}\"; only BehaviorTree.CPP format \"{}\" is supported", kFormatAttribute,
                                     format, kFormatVersion));
    }
  }

  void read_nodes_model(const XMLElement& nodes_model) {
    for (const auto* declaration = nodes_model.FirstChildElement(); declaration != nullptr;
         declaration = declaration->NextSiblingElement()) {
      const std::string_view category = declaration->Name();
      if (!contains(kDeclarationCategories, category)) {
        throw error(declaration, fmt::format("<{}> in <{}> is not a node category (Action, "
                                             "Condition, Decorator, Control, SubTree)",
                                             category, kTreeNodesModel));
      }
      const char* id = declaration->Attribute(kIdAttribute);
      if (id == nullptr || *id == '\0') {
        throw error(declaration, fmt::format("<{}> declaration without an ID", category));
      }
      if (const auto known = declarations_.find(id); known != declarations_.end()) {
        throw error(declaration, fmt::format("node {} is declared twice (also at line {})", id, known->second.line));
      }
      Declaration declared{declaration->GetLineNum(), std::string(category), {}};
      for (const auto* port = declaration->FirstChildElement(); port != nullptr; port = port->NextSiblingElement()) {
        const char* port_name = port->Attribute(kNameAttribute);
        if (!contains(kPortDirections, port->Name()) || port_name == nullptr || *port_name == 0) {
          throw error(port, fmt::format("<{}> in the declaration of {} is not a named "
                                        "input_port, output_port or inout_port",
                                        port->Name(), id));
        }
        declared.ports.emplace_back(port_name);
        if (const auto* model = registry_.find(id); model != nullptr) {
          check_declared_port(*port, *model);
        }
      }
      if (const auto* model = registry_.find(id); model != nullptr) {
        check_declaration(*declaration, declared, *model);
      }
      declarations_.emplace(id, std::move(declared));
    }
  }

  // A declaration of one of showme's nodes must agree with it, or the file was written for
  // another node of the same name and its ports would be misread.
  void check_declared_port(const XMLElement& port, const NodeModel& model) const {
    const std::string_view port_name = port.Attribute(kNameAttribute);
    const auto* port_model = model.find_port(port_name);
    if (port_model == nullptr) {
      throw error(&port, fmt::format("the declaration of {} has port '{}', which showme's {} "
                                     "does not have",
                                     model.id, port_name, model.id));
    }
    if (std::string_view(port.Name()) != kInputPort) {
      throw error(&port, fmt::format("port '{}' of {} is declared as <{}>; it is an <{}>", port_name, model.id,
                                     port.Name(), kInputPort));
    }
    const char* type = port.Attribute(kTypeAttribute);
    if (type != nullptr && std::string_view(type) != port_type_name(port_model->type)) {
      throw error(&port, fmt::format("port '{}' of {} is declared of type {}; it is {}", port_name, model.id, type,
                                     port_type_name(port_model->type)));
    }
  }

  void check_declaration(const XMLElement& element, const Declaration& declared, const NodeModel& model) const {
    if (declared.category != kActionElement) {
      throw error(&element,
                  fmt::format("{} is declared as a {}; it is an {}", model.id, declared.category, kActionElement));
    }
    for (const auto& port : model.ports) {
      if (std::find(declared.ports.begin(), declared.ports.end(), port.name) == declared.ports.end()) {
        throw error(&element, fmt::format("the declaration of {} lacks its port '{}'", model.id, port.name));
      }
    }
  }

  BehaviorTree read_tree(const XMLElement& root, const XMLElement& tree_element) const {
    BehaviorTree tree;
    const char* id = tree_element.Attribute(kIdAttribute);
    if (id == nullptr || *id == '\0') {
      throw error(&tree_element, fmt::format("<{}> without an ID", kBehaviorTreeElement));
    }
    tree.id = id;
    if (const char* main_tree = root.Attribute(kMainTreeAttribute); main_tree != nullptr && tree.id != main_tree) {
      throw error(&root, fmt::format("{}=\"{}\" but the only tree is \"{}\"", kMainTreeAttribute, main_tree, tree.id));
    }
    const auto* top = tree_element.FirstChildElement();
    if (top == nullptr || top->NextSiblingElement() != nullptr) {
      throw error(&tree_element, fmt::format("<{}> must have exactly one child node", kBehaviorTreeElement));
    }
    tree.root = read_node(*top);
    return tree;
  }

  TreeNode read_node(const XMLElement& element) const {
    TreeNode node;
    const std::string_view element_name = element.Name();
    // BT.CPP v4 also reads the older <Action ID="MoveTo"/> spelling of <MoveTo/>.
    const bool generic_action = element_name == kActionElement;
    if (generic_action) {
      const char* id = element.Attribute(kIdAttribute);
      if (id == nullptr || *id == '\0') {
        throw error(&element, "<Action> without an ID");
      }
      node.kind = id;
    } else {
      node.kind = element_name;
    }
    if (const char* name = element.Attribute(kNameAttribute); name != nullptr) {
      node.name = name;
    }

    if (!generic_action && detail::is_control_node(node.kind)) {
      for (const auto* attribute = element.FirstAttribute(); attribute != nullptr; attribute = attribute->Next()) {
        if (std::string_view(attribute->Name()) != kNameAttribute) {
          throw error(&element, fmt::format("unknown port '{}' on control node {}", attribute->Name(), node.kind));
        }
      }
      for (const auto* child = element.FirstChildElement(); child != nullptr; child = child->NextSiblingElement()) {
        node.children.push_back(read_node(*child));
      }
      if (node.children.empty()) {
        throw error(&element, fmt::format("control node {} has no children", node.kind));
      }
      return node;
    }

    const auto declared = declarations_.find(node.kind);
    if (declared == declarations_.end()) {
      throw error(&element, fmt::format("node {} is neither a built-in control node nor "
                                        "declared in <{}>",
                                        node.kind, kTreeNodesModel));
    }
    const auto* model = registry_.find(node.kind);
    if (model == nullptr) {
      throw error(&element,
                  fmt::format("node {} is not one of showme's action nodes ({})", node.kind, join_ids(registry_)));
    }
    if (element.FirstChildElement() != nullptr) {
      throw error(element.FirstChildElement(), fmt::format("action node {} must not have children", node.kind));
    }
    const auto& declared_ports = declared->second.ports;
    for (const auto* attribute = element.FirstAttribute(); attribute != nullptr; attribute = attribute->Next()) {
      const std::string_view attribute_name = attribute->Name();
      if (attribute_name == kNameAttribute || (generic_action && attribute_name == kIdAttribute)) {
        continue;
      }
      if (std::find(declared_ports.begin(), declared_ports.end(), attribute_name) == declared_ports.end()) {
        throw error(&element, fmt::format("unknown port '{}' on {}: <{}> declares no such port", attribute_name,
                                          node.kind, kTreeNodesModel));
      }
      node.ports.push_back({std::string(attribute_name), attribute->Value()});
    }
    try {
      static_cast<void>(model->read(node));
    } catch (const InvalidInputError& problem) {
      throw error(&element, problem.what());
    }
    return node;
  }

  std::string_view source_name_;
  const NodeRegistry& registry_;
  std::map<std::string, Declaration, std::less<>> declarations_;
};

}  // namespace

BehaviorTree load_behavior_tree(std::string_view xml, std::string_view source_name, const NodeRegistry& registry) {
  return Loader(source_name, registry).load(xml);
}

BehaviorTree load_behavior_tree_file(const std::filesystem::path& path, const NodeRegistry& registry) {
  return load_behavior_tree(read_text_file(path, "Behavior Tree file"), path.string(), registry);
}

}  // namespace showme::bt
