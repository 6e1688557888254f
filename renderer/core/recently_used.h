#pragma once
// Lists kept most recently used first, as lucent's bounded caches keep their entries: a hit
// moves to the front, eviction takes from the back.
#include <list>

namespace lucent {

// The first element `match` accepts, moved to the front; nullptr if there is none.
template <typename T, typename Match>
T* findAndRaise(std::list<T>& list, Match&& match) {
  for (auto it = list.begin(); it != list.end(); ++it)
    if (match(*it)) {
      list.splice(list.begin(), list, it);
      return &list.front();
    }
  return nullptr;
}

}  // namespace lucent
