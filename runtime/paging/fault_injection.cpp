#include "runtime/paging/fault_injection.h"

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

namespace fvss::paging {
namespace {

// "L/X/Y" as tile_path's "tiles/L/X/Y.fvt" names it.
std::optional<formats::TileKey> parse_key(const std::string& text) {
  return formats::parse_tile_path("tiles/" + text + ".fvt");
}

// Every byte of the file's second half inverted: what a database rewritten under the reader
// looks like to it (checksums no longer match).
Status overwrite_half(const std::filesystem::path& file) {
  std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
  if (!f) return Error{"cannot open " + file.string() + " to change it"};
  f.seekg(0, std::ios::end);
  const std::streamoff size = f.tellg();
  std::string bytes(static_cast<std::size_t>(size - size / 2), '\0');
  f.seekg(size / 2);
  f.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  for (char& c : bytes) c = static_cast<char>(~c);
  f.seekp(size / 2);
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!f) return Error{"cannot change " + file.string()};
  return Ok{};
}

}  // namespace

Result<std::vector<InjectedFault>> parse_injected_faults(const std::string& spec) {
  std::vector<InjectedFault> faults;
  std::stringstream items(spec);
  for (std::string item; std::getline(items, item, ',');) {
    const auto colon = item.find(':');
    const std::string kind = item.substr(0, colon), rest = colon == std::string::npos ? "" : item.substr(colon + 1);
    InjectedFault f;
    std::string key = rest;
    if (kind == "fail") f.kind = InjectedFault::Kind::kFail;
    else if (kind == "change") f.kind = InjectedFault::Kind::kChange;
    else if (kind == "stall") {
      f.kind = InjectedFault::Kind::kStall;
      const auto seconds = rest.rfind(':');
      char* end = nullptr;
      f.stall_s = seconds == std::string::npos ? 0 : std::strtod(rest.c_str() + seconds + 1, &end);
      if (seconds == std::string::npos || *end != '\0' || !(f.stall_s > 0 && f.stall_s <= 60))
        return Error{"--inject-faults: '" + item + "': a stall is stall:L/X/Y:SECONDS, 0 < SECONDS <= 60"};
      key = rest.substr(0, seconds);
    } else {
      return Error{"--inject-faults: '" + item + "' is not fail:L/X/Y, stall:L/X/Y:S or change:L/X/Y"};
    }
    const auto parsed = parse_key(key);
    if (!parsed) return Error{"--inject-faults: '" + item + "': '" + key + "' is not a tile L/X/Y"};
    f.key = *parsed;
    faults.push_back(f);
  }
  if (faults.empty()) return Error{"--inject-faults: no fault given"};
  return faults;
}

FaultInjectingLoader::FaultInjectingLoader(std::shared_ptr<TileLoader> inner, std::vector<InjectedFault> faults,
                                           std::filesystem::path database_dir)
    : inner_(std::move(inner)), faults_(std::move(faults)), database_dir_(std::move(database_dir)) {}

const InjectedFault* FaultInjectingLoader::find(const formats::TileKey& key, InjectedFault::Kind kind) const {
  for (const InjectedFault& f : faults_)
    if (f.key == key && f.kind == kind) return &f;
  return nullptr;
}

bool FaultInjectingLoader::first_time(std::set<formats::TileKey>& done, const formats::TileKey& key) {
  std::lock_guard lock(mutex_);
  return done.insert(key).second;
}

Result<LoadedTile> FaultInjectingLoader::load(const formats::TileKey& key) {
  if (find(key, InjectedFault::Kind::kFail))
    return Error{formats::tile_path(key) + ": read failed (injected I/O error)"};
  if (const InjectedFault* stall = find(key, InjectedFault::Kind::kStall); stall && first_time(stalled_, key))
    std::this_thread::sleep_for(std::chrono::duration<double>(stall->stall_s));
  auto loaded = inner_->load(key);
  if (loaded && find(key, InjectedFault::Kind::kChange) && first_time(changed_, key))
    if (Status s = overwrite_half(database_dir_ / formats::tile_path(key)); !s) return s.take_error();
  return loaded;
}

}  // namespace fvss::paging
