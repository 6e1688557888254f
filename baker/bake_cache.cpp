#include "bake_cache.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "core/checked_math.h"
#include "core/content_hash.h"

namespace lucent::bake {
namespace fs = std::filesystem;
namespace {

constexpr char kMagic[8] = {'L', 'C', 'N', 'T', 'B', 'A', 'K', 'E'};
constexpr uint32_t kFormatVersion = 2;  // 2: the channels of the transmittance law
constexpr size_t kDigestBytes = 32;
constexpr uint32_t kMaxReasonBytes = 4096;  // a sentence of the baker's (BakeResult::reason)

// Entry layout: magic, version, mode, resolution, reason length, channels, value count,
// overlap, maxDistance, rays, seconds, reason bytes, values (float32, channel after channel),
// then SHA-256 of all before.
struct Header {
  char magic[8];
  uint32_t version, mode, resolution, reasonBytes, channels, unused;
  uint64_t valueCount;
  double overlapFraction, maxDistance;
  uint64_t rays;
  double seconds;
};

template <typename T>
void append(std::string& out, const T* data, size_t count) {
  out.append(reinterpret_cast<const char*>(data), count * sizeof(T));
}

}  // namespace

std::string encodeBakeEntry(const BakeResult& r) {
  const std::vector<float>& values = r.mode == Mode::Texture ? r.map : r.vertexValues;
  Header h{};
  std::memcpy(h.magic, kMagic, sizeof kMagic);
  h.version = kFormatVersion;
  h.mode = static_cast<uint32_t>(r.mode);
  h.resolution = static_cast<uint32_t>(r.resolution);
  const std::string reason = r.reason.substr(0, kMaxReasonBytes);
  h.reasonBytes = static_cast<uint32_t>(reason.size());
  h.channels = static_cast<uint32_t>(r.channels);
  h.valueCount = values.size();
  h.overlapFraction = r.overlapFraction;
  h.maxDistance = r.maxDistance;
  h.rays = r.rays;
  h.seconds = r.seconds;
  std::string out;
  append(out, &h, 1);
  out += reason;
  append(out, values.data(), values.size());
  Sha256 sha;
  sha.update(out);
  out += sha.digest();
  return out;
}

std::optional<BakeResult> decodeBakeEntry(const std::string& bytes) {
  if (bytes.size() < sizeof(Header) + kDigestBytes) return std::nullopt;
  Sha256 sha;
  sha.update(bytes.data(), bytes.size() - kDigestBytes);
  if (sha.digest() != bytes.substr(bytes.size() - kDigestBytes)) return std::nullopt;
  // A matching hash says the bytes are whole, not who wrote them (a shared Redis is written by
  // every replica): the header is checked as a stranger's file would be.
  Header h;
  std::memcpy(&h, bytes.data(), sizeof h);
  if (std::memcmp(h.magic, kMagic, sizeof kMagic) != 0 || h.version != kFormatVersion) return std::nullopt;
  if (h.reasonBytes > kMaxReasonBytes) return std::nullopt;
  const Mode mode = static_cast<Mode>(h.mode);
  if (mode != Mode::Texture && mode != Mode::Vertex) return std::nullopt;
  if (h.channels != 1 && h.channels != 3) return std::nullopt;
  if (h.valueCount % h.channels != 0) return std::nullopt;
  static const SettingDescription* const resolution = settingNamed("resolution");
  if (mode == Mode::Texture && (!accepted(*resolution, h.resolution) || uint64_t(h.resolution) * h.resolution * h.channels != h.valueCount))
    return std::nullopt;
  const std::optional<uint64_t> valueBytes = checkedMul(h.valueCount, sizeof(float));
  const std::optional<uint64_t> withReason = valueBytes ? checkedAdd(*valueBytes, h.reasonBytes) : std::nullopt;
  if (!withReason || *withReason != bytes.size() - sizeof(Header) - kDigestBytes) return std::nullopt;
  BakeResult r;
  r.mode = mode;
  r.resolution = static_cast<int>(h.resolution);
  r.channels = static_cast<int>(h.channels);
  r.overlapFraction = h.overlapFraction;
  r.maxDistance = h.maxDistance;
  r.rays = h.rays;
  r.seconds = h.seconds;
  r.reason = bytes.substr(sizeof(Header), h.reasonBytes);
  std::vector<float>& values = r.mode == Mode::Texture ? r.map : r.vertexValues;
  values.resize(h.valueCount);
  const char* first = bytes.data() + sizeof(Header) + h.reasonBytes;
  std::copy(first, first + *valueBytes, reinterpret_cast<char*>(values.data()));  // memcpy may not take the null of no values
  // t is a fraction of rays, or a mean transmittance (baking.md): anything else would reach the
  // shader as NaN or glare.
  if (!std::all_of(values.begin(), values.end(), [](float t) { return t >= 0.0f && t <= 1.0f; })) return std::nullopt;
  return r;
}

uint64_t maxEntryBytes(const Settings& s, size_t vertexCount) {
  const uint64_t texels = s.mode == Mode::Vertex ? 0 : uint64_t(s.resolution) * s.resolution;
  return sizeof(Header) + kMaxReasonBytes + std::max<uint64_t>(texels, vertexCount) * channelsOf(s.law) * sizeof(float) + kDigestBytes;
}

bool entryFits(const BakeResult& r, const Mesh& mesh, const Settings& settings) {
  if (r.channels != channelsOf(settings.law)) return false;
  if (r.mode == Mode::Texture) return settings.mode != Mode::Vertex && r.resolution == settings.resolution;
  return settings.mode != Mode::Texture && r.vertexValues.size() == mesh.positions.size() * size_t(r.channels);
}

std::string cacheKey(const std::string& geometryHash, int material, const Settings& s) {
  std::ostringstream key;
  key.precision(17);
  key << "lucent-bake-v" << kFormatVersion << ' ' << geometryHash << " material " << material << " mode " << modeName(s.mode)
      << " resolution " << s.resolution << " samples " << s.samples << " maxDistance ";
  if (s.maxDistance)
    key << *s.maxDistance;
  else
    key << "auto";
  key << " falloff " << int(s.falloff) << " law " << int(s.law);
  if (s.law == Law::Transmittance) key << " meanFreePath " << s.meanFreePath.r << ' ' << s.meanFreePath.g << ' ' << s.meanFreePath.b;
  key << " seed " << s.seed << " dilate " << s.dilate << " sampling " << int(s.sampling);
  const std::string text = key.str();
  return sha256Hex(text.data(), text.size());
}

BakeCache::BakeCache(std::string directory, uint64_t maxBytes) : directory_(std::move(directory)), maxBytes_(maxBytes) {}

std::string BakeCache::path(const std::string& key) const { return directory_ + "/" + key + ".bake"; }

std::optional<BakeResult> BakeCache::load(const std::string& key) const {
  const std::string file = path(key);
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::optional<BakeResult> r = decodeBakeEntry(bytes);
  std::error_code ec;
  if (!r) {
    fs::remove(file, ec);  // corrupt or from another version: rebake
    return std::nullopt;
  }
  fs::last_write_time(file, fs::file_time_type::clock::now(), ec);  // most recently used
  return r;
}

void BakeCache::store(const std::string& key, const BakeResult& result) {
  std::lock_guard lock(mutex_);
  std::error_code ec;
  fs::create_directories(directory_, ec);
  const std::string bytes = encodeBakeEntry(result);
  const std::string temp =
      path(key) + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(std::hash<std::thread::id>{}(std::this_thread::get_id()));
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out) {
      fs::remove(temp, ec);
      return;
    }
  }
  fs::rename(temp, path(key), ec);
  if (ec) fs::remove(temp, ec);
  evict();
}

void BakeCache::evict() {
  struct Entry {
    fs::path path;
    fs::file_time_type used;
    uint64_t bytes;
  };
  std::vector<Entry> entries;
  uint64_t total = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(directory_, ec)) {
    if (e.path().extension() != ".bake") continue;
    std::error_code entryEc;
    const uint64_t bytes = e.file_size(entryEc);
    const auto used = e.last_write_time(entryEc);
    if (entryEc) continue;
    entries.push_back({e.path(), used, bytes});
    total += bytes;
  }
  bytes_ = total;
  if (total <= maxBytes_) return;
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return a.used < b.used; });
  for (const Entry& e : entries) {
    if (total <= maxBytes_) break;
    if (fs::remove(e.path, ec)) total -= e.bytes;
  }
  bytes_ = total;
}

}  // namespace lucent::bake
