#pragma once
// A thread-safe cache of immutable, expensive results: looked up under the lock, built outside it (builds
// can take seconds and may use other caches), inserted under it (a concurrent duplicate build keeps the
// first result). `max_entries`: the cache is emptied when it exceeds that many (entries in use stay alive).
#include <cstddef>
#include <limits>
#include <map>
#include <memory>
#include <mutex>

namespace punchkit::detail {

/// Bound of each cache of the mapped-variable set-ups, keyed on (n, beta): up to n^2 doubles an entry
/// (134 MB at n = 4096), so a long parameter study keeps at most this many per kind.
inline constexpr std::size_t mapped_cache_entries = 8;

template <class Key, class Value, class Build>
std::shared_ptr<const Value> shared_cached(std::map<Key, std::shared_ptr<const Value>>& cache, std::mutex& m,
                                           const Key& key, Build build,
                                           std::size_t max_entries = std::numeric_limits<std::size_t>::max()) {
    {
        std::lock_guard<std::mutex> lock(m);
        auto it = cache.find(key);
        if (it != cache.end()) return it->second;
    }
    std::shared_ptr<const Value> value = build();
    std::lock_guard<std::mutex> lock(m);
    if (cache.size() > max_entries) cache.clear();
    return cache.emplace(key, std::move(value)).first->second;
}

}  // namespace punchkit::detail
