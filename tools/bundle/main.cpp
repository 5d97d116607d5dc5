// bundle: making and checking content bundles (runtime/update).
//
//   bundle keygen -o|--out DIR              DIR/bundle.pub, DIR/bundle.key (0600)
//   bundle create --map M --motion M [--poster P] --content-version N [--min-firmware V]
//                 [--rollback] --key SECRET -o|--out FILE
//                                           refuses blobs that fail the runtime's validation
//   bundle info FILE [--json [OUT]]         header and manifest (signature not checked)
//   bundle verify FILE --key PUBLIC...      exit 0 only when intact, signed by one of the keys,
//                                           and its blobs pass the runtime's validation
// Errors: "bundle: FILE: what is wrong" on stderr; exit 1 on failure, 2 on usage.
#include <cstdio>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/cli.hpp"
#include "cli/output.hpp"
#include "core/file_io.hpp"
#include "update/bundle_reader.hpp"
#include "update/bundle_writer.hpp"
#include "update/content_check.hpp"
#include "update/keys.hpp"

namespace {

using namespace kiosk;
using namespace kiosk::update;

struct Args {
  std::string out, map, motion, poster, key, min_firmware = "0", file;
  std::uint64_t content_version = 0;
  std::vector<std::string> keys;
  std::optional<std::string> json;  // --json [OUT]: "" is stdout
  bool rollback = false;
};

void declare(cli::Parser& cli, Args& a) {
  cli::Parser& keygen = cli.command("keygen", "a signing key pair: DIR/bundle.pub, DIR/bundle.key (mode 0600)");
  keygen.option("-o,--out", a.out, "DIR", "where the keys go").required();
  cli::Parser& create = cli.command("create", "a signed bundle of a map and a motion blob (and a poster)");
  create.option("--map", a.map, "MAP.blob", "the map blob").required();
  create.option("--motion", a.motion, "MOTION.blob", "the motion blob").required();
  create.option("--poster", a.poster, "POSTER.png", "the wall poster");
  create
      .option("--content-version", a.content_version, "N", "the bundle's content version (anti-downgrade)",
              std::uint64_t{1}, std::uint64_t{999999999999999999})
      .required();
  create.alias("--version", "--content-version");  // its old spelling; `bundle --version` is the program's
  create.option("--min-firmware", a.min_firmware, "V", "the oldest firmware that may install it");
  create.flag("--rollback", a.rollback, "a rollback bundle (installs over newer content)");
  create.option("--key", a.key, "SECRET", "the secret key that signs it").required();
  create.option("-o,--out", a.out, "FILE", "the bundle to write").required();
  cli::Parser& info = cli.command("info", "header and manifest (the signature is not checked)");
  info.positional("FILE", a.file, "the bundle");
  info.optional_value("--json", a.json, "OUT", "as JSON, to OUT or stdout");
  cli::Parser& verify =
      cli.command("verify", "exit 0 only when intact, signed by one of the keys, and its blobs pass validation");
  verify.positional("FILE", a.file, "the bundle");
  verify.repeated("--key", a.keys, "PUBLIC", "a trusted public key").required();
}

int keygen(const Args& a, const cli::Parser& cli) {
  const auto fail = [&cli](const std::string& why) { return cli.fail(why); };
  if (!crypto_ready()) return fail("libsodium could not be initialised");
  const KeyPair keys = generate_key_pair();
  if (Status s = write_key_pair(a.out, keys); !s) return fail(s.error().message);
  std::printf("%s/bundle.pub (key id %s), %s/bundle.key (secret, mode 0600)\n", a.out.c_str(),
              key_id(keys.public_key).c_str(), a.out.c_str());
  return 0;
}

int create(const Args& a, const cli::Parser& cli) {
  const auto fail = [&cli](const std::string& why) { return cli.fail(why); };
  BundleSpec spec;
  spec.content_version = a.content_version;
  auto fw = parse_firmware_version(a.min_firmware);
  if (!fw) return cli.usage_error("--min-firmware: " + fw.error().message);
  spec.min_firmware = *fw;
  spec.rollback = a.rollback;
  auto key = read_secret_key(a.key);
  if (!key) return fail(key.error().message);
  spec.key = *key;
  spec.blobs = {{BlobKind::motion, a.motion}, {BlobKind::map, a.map}};
  if (!a.poster.empty()) spec.blobs.push_back({BlobKind::poster, a.poster});
  auto motion = MappedFile::open(a.motion);
  if (!motion) return fail(motion.error().message);
  auto map = MappedFile::open(a.map);
  if (!map) return fail(map.error().message);
  if (auto facts = check_content(motion->bytes(), motion->path(), map->bytes(), map->path()); !facts)
    return fail(facts.error().message);
  if (!a.poster.empty()) {
    auto poster = MappedFile::open(a.poster);
    if (!poster) return fail(poster.error().message);
    if (Status s = check_poster(poster->bytes(), poster->path()); !s) return fail(s.error().message);
  }
  auto written = write_bundle(spec, a.out);
  if (!written) return fail(written.error().message);
  std::printf("%s: content v%llu, %zu blobs\n", a.out.c_str(), static_cast<unsigned long long>(spec.content_version),
              written->blobs.size());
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

int info(const Args& a, const cli::Parser& cli) {
  const auto fail = [&cli](const std::string& why) { return cli.fail(why); };
  if (a.json)
    if (Status s = cli::check_output(*a.json); !s) return fail(s.error().message);
  auto source = FileSource::open(a.file);
  if (!source) return fail(source.error().message);
  auto r = BundleReader::inspect(std::make_unique<FileSource>(std::move(*source)));
  if (!r) return fail(r.error().message);
  if (a.json) {
    const std::string text = manifest_json(*r).dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
    if (Status s = cli::write_output(*a.json, text); !s) return fail(s.error().message);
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

int verify(const Args& a, const cli::Parser& cli) {
  const auto fail = [&cli](const std::string& why) { return cli.fail(why); };
  auto keys = read_public_keys(a.keys);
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
  Args a;
  cli::Parser cli("bundle", "making and checking content bundles (runtime/update)");
  declare(cli, a);
  if (auto exit = cli.parse(argc, argv)) return *exit;
  if (cli.command() == "keygen") return keygen(a, cli);
  if (cli.command() == "create") return create(a, cli);
  if (cli.command() == "info") return info(a, cli);
  return verify(a, cli);
}
