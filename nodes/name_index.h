#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <vector>

namespace bumpview::nodes {

/// A table from names to small values for the lookups of every node-type and field name a
/// parser reads (they were a tenth of a node world's load time as std::unordered_map): a
/// cheap inline hash of the length and the first and last 8 bytes, a power-of-two table at
/// most half full, linear probing, the hash compared before the bytes. Keys are views: the
/// owner keeps the strings alive and in place (or calls clear() and inserts them again).
template <class Value>
class NameIndex {
public:
    /// The value of `name`, or nullptr.
    const Value* find(std::string_view name) const {
        if (slots_.empty()) return nullptr;
        const std::uint64_t h = hash(name);
        const std::size_t mask = slots_.size() - 1;
        for (std::size_t i = h & mask;; i = (i + 1) & mask) {
            const Slot& slot = slots_[i];
            if (!slot.used) return nullptr;
            if (slot.hash == h && slot.name == name) return &slot.value;
        }
    }
    /// Adds `name`. Expects: find(name) == nullptr.
    void insert(std::string_view name, Value value) {
        if ((count_ + 1) * 2 > slots_.size()) grow();
        place(Slot{name, hash(name), value, true});
        ++count_;
    }
    void clear() {
        slots_.clear();
        count_ = 0;
    }

private:
    struct Slot {
        std::string_view name;
        std::uint64_t hash = 0;
        Value value{};
        bool used = false;
    };

    static std::uint64_t hash(std::string_view name) {
        std::uint64_t first = 0, last = 0;
        if (name.size() >= 8) {
            std::memcpy(&first, name.data(), 8);
            std::memcpy(&last, name.data() + name.size() - 8, 8);
        } else {
            for (std::size_t i = 0; i < name.size(); ++i) first |= std::uint64_t{static_cast<unsigned char>(name[i])} << (8 * i);
        }
        // Multiply-xorshift mixing; the low bits pick the slot.
        std::uint64_t h = (first * 0x9E3779B97F4A7C15ull) ^ std::rotl(last * 0xC2B2AE3D27D4EB4Full, 31) ^ name.size();
        h ^= h >> 32;
        h *= 0xD6E8FEB86659FD93ull;
        return h ^ (h >> 29);
    }
    void place(const Slot& slot) {
        const std::size_t mask = slots_.size() - 1;
        std::size_t i = slot.hash & mask;
        while (slots_[i].used) i = (i + 1) & mask;
        slots_[i] = slot;
    }
    void grow() {
        std::vector<Slot> old = std::move(slots_);
        slots_.assign(old.empty() ? 16 : old.size() * 2, Slot{});
        for (const Slot& slot : old)
            if (slot.used) place(slot);
    }

    std::vector<Slot> slots_;
    std::size_t count_ = 0;
};

}  // namespace bumpview::nodes
