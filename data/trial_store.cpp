#include "data/trial_store.h"

#include "data/sqlite_sink.h"

namespace balance::data {

std::unique_ptr<TrialStore> openTrialStore(const std::string& path, const StoreOptions& options) {
  return std::make_unique<SqliteSink>(path, options);
}

std::unique_ptr<protocols::TrialSink> openTrialSink(const std::string& path,
                                                    const StoreOptions& options) {
  return openTrialStore(path, options);
}

}  // namespace balance::data
