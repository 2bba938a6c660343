// Faults injected into a database's tile reads, to show that a flight survives them (fvss-fly
// --inject-faults SPEC, headless or in the viewer; a testing aid: `change` rewrites the
// database's files). SPEC is a comma-separated list of
//   fail:L/X/Y      every read of tile (L, X, Y) fails, as an I/O error would
//   stall:L/X/Y:S   the first read of the tile stalls S seconds (0 < S <= 60), then succeeds
//   change:L/X/Y    once the tile has been read, its file on disk is overwritten with other bytes
//                   (a database rewritten under a running simulator): later reads see them
// The pager's own rules then apply (pager.h): a failed tile is reported once with its file and
// its parent stays drawn; a stalled read holds one loader thread while the others go on, and is
// reported once when it lands (PagerOptions::slow_load_s).
#pragma once

#include <filesystem>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "formats/result.h"
#include "formats/tile_key.h"
#include "runtime/paging/tile_loader.h"

namespace fvss::paging {

struct InjectedFault {
  enum class Kind { kFail, kStall, kChange };
  Kind kind = Kind::kFail;
  formats::TileKey key;
  double stall_s = 0;
};

// One error line naming the bad item.
Result<std::vector<InjectedFault>> parse_injected_faults(const std::string& spec);

class FaultInjectingLoader final : public TileLoader {
 public:
  FaultInjectingLoader(std::shared_ptr<TileLoader> inner, std::vector<InjectedFault> faults,
                       std::filesystem::path database_dir);
  Result<LoadedTile> load(const formats::TileKey& key) override;

 private:
  const InjectedFault* find(const formats::TileKey& key, InjectedFault::Kind kind) const;
  bool first_time(std::set<formats::TileKey>& done, const formats::TileKey& key);

  std::shared_ptr<TileLoader> inner_;
  std::vector<InjectedFault> faults_;
  std::filesystem::path database_dir_;
  std::mutex mutex_;
  std::set<formats::TileKey> stalled_, changed_;  // guarded by mutex_
};

}  // namespace fvss::paging
