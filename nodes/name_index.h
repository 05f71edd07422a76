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
/// most half full, linear probing. A slot keeps those two words, so a name of at most 16
/// bytes (nearly all of them) is compared as the length and two words, without a memcmp call
/// (8 % of a node world's samples went to memcmp); longer ones compare their bytes too. Keys
/// are views: the owner keeps the strings alive and in place (or calls clear() and inserts
/// them again).
template <class Value>
class NameIndex {
public:
    /// The value of `name`, or nullptr.
    const Value* find(std::string_view name) const {
        if (slots_.empty()) return nullptr;
        const Words w = words(name);
        const std::uint64_t h = hash(w, name.size());
        const std::size_t mask = slots_.size() - 1;
        for (std::size_t i = h & mask;; i = (i + 1) & mask) {
            const Slot& slot = slots_[i];
            if (!slot.used) return nullptr;
            if (slot.hash == h && slot.words.first == w.first && slot.words.last == w.last &&
                slot.name.size() == name.size() && (name.size() <= 16 || slot.name == name))
                return &slot.value;
        }
    }
    /// Adds `name`. Expects: find(name) == nullptr.
    void insert(std::string_view name, Value value) {
        if ((count_ + 1) * 2 > slots_.size()) grow();
        const Words w = words(name);
        place(Slot{name, w, hash(w, name.size()), value, true});
        ++count_;
    }
    void clear() {
        slots_.clear();
        count_ = 0;
    }

private:
    /// The first and the last 8 bytes of a name (they overlap under 16 bytes); under 8 bytes,
    /// all of them in `first` and 0 in `last`. With the length they are the whole name up to 16.
    struct Words {
        std::uint64_t first = 0;
        std::uint64_t last = 0;
    };
    struct Slot {
        std::string_view name;
        Words words;
        std::uint64_t hash = 0;
        Value value{};
        bool used = false;
    };

    static Words words(std::string_view name) {
        Words w;
        if (name.size() >= 8) {
            std::memcpy(&w.first, name.data(), 8);
            std::memcpy(&w.last, name.data() + name.size() - 8, 8);
        } else {
            for (std::size_t i = 0; i < name.size(); ++i) w.first |= std::uint64_t{static_cast<unsigned char>(name[i])} << (8 * i);
        }
        return w;
    }
    static std::uint64_t hash(Words w, std::size_t size) {
        // Multiply-xorshift mixing; the low bits pick the slot.
        std::uint64_t h = (w.first * 0x9E3779B97F4A7C15ull) ^ std::rotl(w.last * 0xC2B2AE3D27D4EB4Full, 31) ^ size;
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
