// Internal: values derived from a robot model alone (its links' collision shapes, self-pair
// tables), built once per model and shared by every CollisionWorld made from it. A world is
// made per sampled scene and per benchmarked problem; a real UR5's meshes take ~0.1 s to
// prepare. Entries die with their model (no model is kept alive by the cache).
#pragma once

#include <mbm/robot_model.h>

#include <memory>
#include <mutex>
#include <vector>

namespace mbm::detail {

template <class Key, class Value>
class ModelCache {
 public:
  /// The value for (model, key): made by `make()` on first use. Thread-safe; two threads
  /// asking at once may both make it (the values are equal; one is kept).
  template <class Make>
  std::shared_ptr<const Value> get(const RobotModelPtr& model, const Key& key, Make&& make) {
    const std::weak_ptr<const RobotModel> owner = model;
    {
      std::lock_guard lock(mutex_);
      std::erase_if(entries_, [](const Entry& e) { return e.model.expired(); });
      for (const Entry& e : entries_)
        if (!e.model.owner_before(owner) && !owner.owner_before(e.model) && e.key == key) return e.value;
    }
    std::shared_ptr<const Value> value = make();  // outside the lock: may take a while
    std::lock_guard lock(mutex_);
    entries_.push_back({owner, key, value});
    return value;
  }

 private:
  struct Entry {
    std::weak_ptr<const RobotModel> model;
    Key key;
    std::shared_ptr<const Value> value;  // may be null (nothing worth keeping)
  };
  std::mutex mutex_;
  std::vector<Entry> entries_;
};

}  // namespace mbm::detail
