#include "nodes/node_type.h"

#include <sstream>

#include "core/assert.h"

namespace bumpview::nodes {

NodeType::NodeType(std::string name, const NodeType* parent, std::string interfaces, std::string containerField,
                   bool isAbstract)
    : name_{std::move(name)}, parent_{parent}, containerField_{std::move(containerField)}, isAbstract_{isAbstract} {
    std::istringstream words{interfaces};
    for (std::string word; words >> word;) interfaces_.push_back(word);
    if (parent_ != nullptr) {
        for (const FieldSpec& f : parent_->fields()) addField(f);
        if (containerField_.empty()) containerField_ = parent_->containerField();
    }
}

const FieldSpec* NodeType::findField(std::string_view name) const {
    const int i = fieldIndex(name);
    return i < 0 ? nullptr : &fields_[static_cast<std::size_t>(i)];
}

int NodeType::fieldIndex(std::string_view name) const {
    const std::uint16_t* index = byName_.find(name);
    return index == nullptr ? -1 : *index;
}

std::vector<std::string_view> NodeType::fieldNames() const {
    std::vector<std::string_view> names;
    names.reserve(fields_.size());
    for (const FieldSpec& f : fields_) names.push_back(f.name);
    return names;
}

bool NodeType::isA(std::string_view typeName) const {
    for (const NodeType* t = this; t != nullptr; t = t->parent_) {
        if (t->name_ == typeName) return true;
        for (const std::string& i : t->interfaces_) {
            if (i == typeName) return true;
            const NodeType* abstract = NodeRegistry::standard().find(i);
            if (abstract != nullptr && abstract != t && abstract->isA(typeName)) return true;
        }
    }
    return false;
}

bool NodeType::fitsInto(std::string_view allowedTypes) const {
    if (allowedTypes.empty()) return true;
    std::size_t start = 0;
    while (start < allowedTypes.size()) {
        std::size_t end = allowedTypes.find(' ', start);
        if (end == std::string_view::npos) end = allowedTypes.size();
        if (end > start && isA(allowedTypes.substr(start, end - start))) return true;
        start = end + 1;
    }
    return false;
}

const FieldSpec& NodeType::addField(FieldSpec spec) {
    BUMPVIEW_ASSERT(byName_.find(spec.name) == nullptr, "nodes::NodeType::addField(): duplicate field");
    BUMPVIEW_ASSERT(fields_.size() < kMaxFields, "nodes::NodeType::addField(): more than kMaxFields fields");
    spec.index = static_cast<std::uint16_t>(fields_.size());
    const FieldSpec* before = fields_.data();
    fields_.push_back(std::move(spec));
    if (fields_.data() == before) {
        byName_.insert(fields_.back().name, fields_.back().index);
    } else {
        // The names moved with the vector (short ones live inside each std::string).
        byName_.clear();
        for (const FieldSpec& f : fields_) byName_.insert(f.name, f.index);
    }
    return fields_.back();
}

const NodeType* NodeRegistry::find(std::string_view name) const {
    const NodeType* const* type = byName_.find(name);
    return type == nullptr ? nullptr : *type;
}

std::vector<std::string_view> NodeRegistry::concreteNames() const {
    std::vector<std::string_view> names;
    for (const auto& t : types_)
        if (!t->isAbstract()) names.push_back(t->name());
    return names;
}

NodeType& NodeRegistry::add(std::unique_ptr<NodeType> type) {
    BUMPVIEW_ASSERT(find(type->name()) == nullptr, "nodes::NodeRegistry::add(): duplicate type");
    NodeType& t = *type;
    types_.push_back(std::move(type));
    byName_.insert(t.name(), &t);
    return t;
}

}  // namespace bumpview::nodes
