// bundle: making and checking content bundles (runtime/update).
//
//   bundle keygen --out DIR                 DIR/bundle.pub, DIR/bundle.key (0600)
//   bundle create --map M --motion M [--poster P] --version N [--min-firmware V] [--rollback]
//                 --key SECRET -o FILE      refuses blobs that fail the runtime's validation
//   bundle info FILE [--json]               header and manifest (signature not checked)
//   bundle verify FILE --key PUBLIC...      exit 0 only when intact, signed by one of the keys,
//                                           and its blobs pass the runtime's validation
// Errors: "bundle: FILE: what is wrong" on stderr; exit 1 on failure, 2 on usage.
#include <cstdio>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/file_io.hpp"
#include "update/bundle_reader.hpp"
#include "update/bundle_writer.hpp"
#include "update/content_check.hpp"
#include "update/keys.hpp"

namespace {

using namespace kiosk;
using namespace kiosk::update;

constexpr const char* kUsage =
    "usage: bundle keygen --out DIR\n"
    "       bundle create --map MAP.blob --motion MOTION.blob [--poster POSTER.png] --version N\n"
    "                     [--min-firmware V] [--rollback] --key SECRET -o FILE\n"
    "       bundle info FILE [--json]\n"
    "       bundle verify FILE --key PUBLIC [--key PUBLIC...]\n";

struct Args {
  std::string command, file;
  std::map<std::string, std::vector<std::string>> values;
  bool json = false, rollback = false;
  std::string one(const std::string& k) const { return values.count(k) ? values.at(k).back() : std::string{}; }
};

int usage(const std::string& why) {
  if (!why.empty()) std::fprintf(stderr, "bundle: %s\n", why.c_str());
  std::fputs(kUsage, stderr);
  return 2;
}

int fail(const std::string& message) {
  std::fprintf(stderr, "bundle: %s\n", message.c_str());
  return 1;
}

bool parse(int argc, char** argv, Args& a, std::string& why) {
  static const char* value_options[] = {"--out",     "--map",          "--motion", "--poster",
                                        "--version", "--min-firmware", "--key",    "-o"};
  a.command = argv[1];
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    bool known = false;
    for (const char* o : value_options)
      if (arg == o) {
        if (i + 1 >= argc) return (why = arg + " needs a value"), false;
        a.values[arg].push_back(argv[++i]);
        known = true;
      }
    if (known) continue;
    if (arg == "--json") a.json = true;
    else if (arg == "--rollback") a.rollback = true;
    else if (arg.rfind("-", 0) == 0 || !a.file.empty()) return (why = "unknown argument " + arg), false;
    else a.file = arg;
  }
  return true;
}

int keygen(const Args& a) {
  if (a.one("--out").empty()) return usage("keygen needs --out DIR");
  if (!crypto_ready()) return fail("libsodium could not be initialised");
  const KeyPair keys = generate_key_pair();
  if (Status s = write_key_pair(a.one("--out"), keys); !s) return fail(s.error().message);
  std::printf("%s/bundle.pub (key id %s), %s/bundle.key (secret, mode 0600)\n", a.one("--out").c_str(),
              key_id(keys.public_key).c_str(), a.one("--out").c_str());
  return 0;
}

int create(const Args& a) {
  for (const char* k : {"--map", "--motion", "--version", "--key", "-o"})
    if (a.one(k).empty()) return usage(std::string("create needs ") + k);
  BundleSpec spec;
  const std::string version = a.one("--version");
  if (version.find_first_not_of("0123456789") != std::string::npos || version.size() > 18 || version == "0" ||
      version[0] == '0')
    return usage("--version must be a whole number >= 1");
  spec.content_version = std::stoull(version);
  auto fw = parse_firmware_version(a.one("--min-firmware").empty() ? "0" : a.one("--min-firmware"));
  if (!fw) return usage("--min-firmware: " + fw.error().message);
  spec.min_firmware = *fw;
  spec.rollback = a.rollback;
  auto key = read_secret_key(a.one("--key"));
  if (!key) return fail(key.error().message);
  spec.key = *key;
  spec.blobs = {{BlobKind::motion, a.one("--motion")}, {BlobKind::map, a.one("--map")}};
  if (!a.one("--poster").empty()) spec.blobs.push_back({BlobKind::poster, a.one("--poster")});
  auto motion = MappedFile::open(a.one("--motion"));
  if (!motion) return fail(motion.error().message);
  auto map = MappedFile::open(a.one("--map"));
  if (!map) return fail(map.error().message);
  if (auto facts = check_content(motion->bytes(), motion->path(), map->bytes(), map->path()); !facts)
    return fail(facts.error().message);
  if (!a.one("--poster").empty()) {
    auto poster = MappedFile::open(a.one("--poster"));
    if (!poster) return fail(poster.error().message);
    if (Status s = check_poster(poster->bytes(), poster->path()); !s) return fail(s.error().message);
  }
  auto written = write_bundle(spec, a.one("-o"));
  if (!written) return fail(written.error().message);
  std::printf("%s: content v%llu, %zu blobs\n", a.one("-o").c_str(),
              static_cast<unsigned long long>(spec.content_version), written->blobs.size());
  return 0;
}

nlohmann::json manifest_json(const BundleReader& r) {
  const Manifest& m = r.manifest();
  nlohmann::json j{{"file", r.name()},
                   {"format_version", r.summary().header.format_version},
                   {"content_version", m.content_version},
                   {"min_firmware", m.min_firmware.text()},
                   {"created", m.created},
                   {"rollback", m.rollback},
                   {"signed", r.summary().header.signature_size != 0},
                   {"signature_checked", false},
                   {"blobs", nlohmann::json::array()}};
  for (const ManifestBlob& b : m.blobs)
    j["blobs"].push_back({{"kind", blob_kind_name(b.kind)},
                          {"offset", b.offset},
                          {"size", b.size},
                          {"blake2b_256", hex(b.hash.data(), b.hash.size())}});
  return j;
}

int info(const Args& a) {
  if (a.file.empty()) return usage("info needs a FILE");
  auto source = FileSource::open(a.file);
  if (!source) return fail(source.error().message);
  auto r = BundleReader::inspect(std::make_unique<FileSource>(std::move(*source)));
  if (!r) return fail(r.error().message);
  if (a.json) {
    std::printf("%s\n", manifest_json(*r).dump(2, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
    return 0;
  }
  const Manifest& m = r->manifest();
  std::printf("%s\n  content version %llu, min firmware %s, created %s%s\n", a.file.c_str(),
              static_cast<unsigned long long>(m.content_version), m.min_firmware.text().c_str(), m.created.c_str(),
              m.rollback ? ", ROLLBACK bundle" : "");
  std::printf("  signature: %s (not checked here; use bundle verify)\n",
              r->summary().header.signature_size ? "ed25519" : "none");
  for (const ManifestBlob& b : m.blobs)
    std::printf("  %-6s %12llu bytes at %10llu  blake2b-256 %s\n", blob_kind_name(b.kind),
                static_cast<unsigned long long>(b.size), static_cast<unsigned long long>(b.offset),
                hex(b.hash.data(), b.hash.size()).c_str());
  return 0;
}

int verify(const Args& a) {
  if (a.file.empty()) return usage("verify needs a FILE");
  if (!a.values.count("--key")) return usage("verify needs --key PUBLIC");
  auto keys = read_public_keys(a.values.at("--key"));
  if (!keys) return fail(keys.error().message);
  auto r = BundleReader::open_file(a.file, *keys);
  if (!r) return fail(r.error().message);
  if (Status s = r->verify_blobs(); !s) return fail(s.error().message);
  // Blobs sit at 64-byte aligned offsets: validate them in place in a mapping of the bundle.
  auto mapped = MappedFile::open(a.file);
  if (!mapped) return fail(mapped.error().message);
  const auto blob_bytes = [&](BlobKind k) {
    const ManifestBlob* b = r->manifest().find(k);
    return mapped->bytes().subspan(b->offset, b->size);
  };
  auto facts = check_content(blob_bytes(BlobKind::motion), a.file + ": motion blob", blob_bytes(BlobKind::map),
                             a.file + ": map blob");
  if (!facts) return fail(facts.error().message);
  if (r->manifest().find(BlobKind::poster))
    if (Status s = check_poster(blob_bytes(BlobKind::poster), a.file + ": poster"); !s) return fail(s.error().message);
  std::printf("%s: intact, signed by key %s; content v%llu: %u motion frames, %u destinations, every route planned\n",
              a.file.c_str(), key_id(r->summary().signer).c_str(),
              static_cast<unsigned long long>(r->manifest().content_version), facts->motion_frames,
              facts->destinations);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage("");
  if (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  Args a;
  std::string why;
  if (!parse(argc, argv, a, why)) return usage(why);
  if (a.command == "keygen") return keygen(a);
  if (a.command == "create") return create(a);
  if (a.command == "info") return info(a);
  if (a.command == "verify") return verify(a);
  return usage("unknown command " + a.command);
}
