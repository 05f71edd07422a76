#include <iostream>
#include <map>
#include <set>
#include <string>
#include <unordered_set>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "apps/commands.h"
#include "core/diagnostics.h"
#include "core/shortest_decimal.h"
#include "parser/load.h"

namespace bumpview {

namespace {

using nodes::Node;

// Every node reachable from the roots (fields, PROTO expansions, Inline contents), once each.
std::vector<const Node*> reachableNodes(const nodes::Scene& scene) {
    std::vector<const Node*> order;
    std::unordered_set<const Node*> seen;
    std::vector<const Node*> stack(scene.roots().rbegin(), scene.roots().rend());
    while (!stack.empty()) {
        const Node* node = stack.back();
        stack.pop_back();
        if (node == nullptr || !seen.insert(node).second) continue;
        order.push_back(node);
        for (auto it = node->expansion().rbegin(); it != node->expansion().rend(); ++it) stack.push_back(*it);
        for (std::size_t i = node->type().fields().size(); i-- > 0;) {
            const nodes::FieldValue& value = node->value(i);
            if (const auto* single = std::get_if<nodes::SFNode>(&value)) stack.push_back(*single);
            else if (const auto* multiple = std::get_if<nodes::MFNode>(&value))
                stack.insert(stack.end(), multiple->rbegin(), multiple->rend());
        }
    }
    return order;
}

std::string describeNode(const Node& node) {
    return node.defName().empty() ? node.type().name() : node.type().name() + " '" + node.defName() + "'";
}

// A texture with its first URL, so that authors see which image a normal map comes from.
std::string describeTexture(const Node& node) {
    const auto* urls = node.find<nodes::MFString>("url");
    if (urls == nullptr || urls->empty()) return describeNode(node);
    return describeNode(node) + " \"" + urls->front() + "\"";
}

// A float as its shortest decimal form (0.01, not the double 0.009999999776482582).
nlohmann::json floatValue(float value) { return std::stod(core::shortestDecimal(value)); }

nlohmann::json bumpUses(const std::vector<const Node*>& nodesInScene) {
    nlohmann::json uses = nlohmann::json::array();
    const auto add = [&](const Node& node, const char* field, nlohmann::json value) {
        uses.push_back({{"node", describeNode(node)}, {"field", field}, {"value", std::move(value)}});
    };
    for (const Node* node : nodesInScene) {
        const std::string& type = node->type().name();
        const auto nodeName = [&](const char* field) -> nlohmann::json {
            const auto* v = node->find<nodes::SFNode>(field);
            return v != nullptr && *v != nullptr ? nlohmann::json(describeTexture(**v)) : nlohmann::json(nullptr);
        };
        const auto isSet = [&](const char* field) {
            const int i = node->type().fieldIndex(field);
            return i >= 0 && node->isSet(static_cast<std::size_t>(i));
        };
        if (type == "Appearance" || type == "KambiAppearance") {
            if (isSet("normalMap")) add(*node, "normalMap", nodeName("normalMap"));
            if (isSet("heightMap")) add(*node, "heightMap", nodeName("heightMap"));
            if (isSet("heightMapScale")) add(*node, "heightMapScale", floatValue(node->get<float>("heightMapScale")));
        } else if (node->type().findField("normalTexture") != nullptr) {
            if (isSet("normalTexture")) add(*node, "normalTexture", nodeName("normalTexture"));
            if (isSet("normalScale")) add(*node, "normalScale", floatValue(node->get<float>("normalScale")));
        } else if (type == "MultiTexture") {
            if (const auto* modes = node->find<nodes::MFString>("mode")) add(*node, "mode", *modes);
        }
    }
    return uses;
}

nlohmann::json summarize(const nodes::Scene& scene) {
    const std::vector<const Node*> all = reachableNodes(scene);
    std::map<std::string, int> counts;
    for (const Node* node : all) ++counts[node->type().name()];
    std::set<std::string> defs;
    for (const auto& [name, node] : scene.defs()) defs.insert(name);
    nlohmann::json protos = nlohmann::json::array();
    for (const auto& proto : scene.protos()) {
        nlohmann::json p = {{"name", proto->name},
                            {"external", proto->external},
                            {"fields", proto->type->fields().size()}};
        if (proto->external) p["resolved"] = proto->resolved != nullptr;
        protos.push_back(std::move(p));
    }
    nlohmann::json routes = nlohmann::json::array();
    for (const nodes::Route& r : scene.routes())
        routes.push_back(r.fromNode->defName() + "." + r.fromField + " TO " + r.toNode->defName() + "." + r.toField);
    static constexpr const char* kEncodings[] = {"VRML", "X3D classic", "X3D XML"};
    return {{"file", scene.url()},
            {"encoding", kEncodings[static_cast<int>(scene.header().encoding)]},
            {"version", scene.header().version},
            {"profile", scene.header().profile},
            {"nodeCounts", counts},
            {"defNames", defs},
            {"prototypes", protos},
            {"routes", routes},
            {"inlineFiles", scene.inlineScenes().size()},
            {"bumpMapping", bumpUses(all)}};
}

// The heading, then each entry on its own indented line, or "(none)".
template <typename Print>
void printList(const char* heading, const nlohmann::json& entries, Print print) {
    std::cout << heading << ":" << (entries.empty() ? " (none)\n" : "\n");
    for (const auto& entry : entries) {
        std::cout << "  ";
        print(entry);
        std::cout << "\n";
    }
}

void printText(const nlohmann::json& info) {
    std::cout << "file: " << info["file"].get<std::string>() << "\n";
    std::cout << "encoding: " << info["encoding"].get<std::string>() << " " << info["version"].get<std::string>();
    if (!info["profile"].get<std::string>().empty()) std::cout << ", profile " << info["profile"].get<std::string>();
    std::cout << "\nnodes:\n";
    for (const auto& [type, count] : info["nodeCounts"].items()) std::cout << "  " << type << ": " << count << "\n";
    std::cout << "DEF names:";
    for (const auto& name : info["defNames"]) std::cout << " " << name.get<std::string>();
    std::cout << (info["defNames"].empty() ? " (none)\n" : "\n");
    printList("prototypes", info["prototypes"], [](const nlohmann::json& p) {
        std::cout << (p["external"].get<bool>() ? "EXTERNPROTO " : "PROTO ") << p["name"].get<std::string>() << " ("
                  << p["fields"] << " fields)";
    });
    printList("routes", info["routes"], [](const nlohmann::json& r) { std::cout << r.get<std::string>(); });
    printList("bump mapping", info["bumpMapping"], [](const nlohmann::json& use) {
        const nlohmann::json& value = use["value"];
        std::cout << use["node"].get<std::string>() << "." << use["field"].get<std::string>() << " = "
                  << (value.is_string() ? value.get<std::string>() : value.dump());
    });
}

}  // namespace

void addInfoCommand(CLI::App& app) {
    struct Options {
        std::string file;
        bool json = false;
    };
    auto options = std::make_shared<Options>();
    CLI::App* command = app.add_subcommand("info", "Summarise a world: nodes, DEFs, prototypes, routes, bump mapping");
    command->add_option("FILE", options->file, "world file")->required();
    command->add_flag("--json", options->json, "print JSON");
    command->callback([options] {
        core::SourceManager sources;
        core::DiagnosticList diagnostics;
        const auto scene = parser::loadFile(options->file, sources, diagnostics);
        for (const core::Diagnostic& d : diagnostics.all()) std::cerr << commandDiagnostic("info", d, sources) << '\n';
        const nlohmann::json info = summarize(*scene);
        if (options->json) std::cout << info.dump(2) << "\n";
        else printText(info);
        if (diagnostics.hasErrors()) throw CLI::RuntimeError(1);
    });
}

}  // namespace bumpview
