#pragma once
// What a worker thread keeps from one trial to the next on behalf of the
// layers above the harness, which the harness neither makes nor looks into:
// e.g. the experiments' stereo renderer with its OSMesa context
// (skills/trial_rendering.hpp), too costly to make for every trial.
#include <map>
#include <memory>
#include <typeindex>
#include <typeinfo>

namespace oac::harness {

class WorkerCache {
 public:
  WorkerCache() = default;
  WorkerCache(const WorkerCache&) = delete;
  WorkerCache& operator=(const WorkerCache&) = delete;

  // The worker's one T: made by `make()` (which returns a std::unique_ptr<T>)
  // the first time any of its trials asks, then the same object until the
  // worker ends. A worker runs the trials of one workcell, so T may depend on
  // the workcell, never on a trial.
  template <class T, class Make>
  T& get(Make&& make) {
    std::shared_ptr<void>& slot = items_[std::type_index(typeid(T))];
    if (!slot) slot = std::shared_ptr<T>(make());
    return *static_cast<T*>(slot.get());
  }

 private:
  // shared_ptr<void> keeps the deleter of the T it was made from.
  std::map<std::type_index, std::shared_ptr<void>> items_;
};

}  // namespace oac::harness
