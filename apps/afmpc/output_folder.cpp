#include "output_folder.hpp"

#include <algorithm>
#include <fstream>
#include <set>
#include <system_error>
#include <utility>
#include <vector>

#include "afmpc/io/config_error.hpp"
#include "afmpc/io/run_output.hpp"

namespace afmpc::cli {
namespace {

namespace fs = std::filesystem;

/// What a folder holds, as paths relative to it ("E1/pid.csv"; folders end in '/'), outside
/// the sub-folders that have their own manifest.
struct Inventory {
  bool has_manifest = false;
  std::vector<std::string> recorded;    ///< files the manifest lists
  std::vector<std::string> unrecorded;  ///< files it does not list
  std::vector<std::string> folders;     ///< every sub-folder
  std::set<std::string> listed;         ///< the manifest's lines
};

[[noreturn]] void fail(const fs::path& dir, const std::string& problem) {
  throw io::ConfigError(dir.string() + ": " + problem);
}

/// The manifest's paths; a line that is absolute or climbs out with ".." lists nothing.
std::set<std::string> read_manifest(const fs::path& file) {
  std::set<std::string> out;
  std::ifstream in(file, std::ios::binary);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line.front() == '#') continue;
    const fs::path p(line);
    const bool climbs = std::any_of(p.begin(), p.end(), [](const fs::path& part) { return part == ".."; });
    if (p.is_relative() && !climbs) out.insert(line);
  }
  return out;
}

Inventory scan(const fs::path& dir, const std::string& claimed) {
  Inventory inv;
  std::error_code ec;
  inv.has_manifest = fs::exists(dir / kManifestName, ec);
  if (inv.has_manifest) inv.listed = read_manifest(dir / kManifestName);
  fs::recursive_directory_iterator it(dir, ec);
  for (const fs::recursive_directory_iterator end; !ec && it != end; it.increment(ec)) {
    const std::string rel = it->path().lexically_relative(dir).generic_string();
    if (rel == kManifestName || rel == claimed) continue;
    if (!it->is_symlink() && it->is_directory()) {
      if (fs::exists(it->path() / kManifestName)) {
        it.disable_recursion_pending();  // another command's output folder: not ours
      } else {
        inv.folders.push_back(rel + "/");
      }
      continue;
    }
    (inv.listed.count(rel) != 0 ? inv.recorded : inv.unrecorded).push_back(rel);
  }
  if (ec) fail(dir, "cannot list the output folder: " + ec.message());
  for (auto* names : {&inv.recorded, &inv.unrecorded, &inv.folders}) std::sort(names->begin(), names->end());
  return inv;
}

/// "'a', 'b', 'c' and 4 more" of `names` in their order.
std::string some_of(const std::vector<std::string>& names) {
  std::string out;
  const std::size_t shown = std::min<std::size_t>(names.size(), 3);
  for (std::size_t i = 0; i < shown; ++i) out += (i == 0 ? "'" : ", '") + names[i] + "'";
  if (names.size() > shown) out += " and " + std::to_string(names.size() - shown) + " more";
  return out;
}

/// The names in `dir`, the manifest last (it says nothing to the reader of "it holds ...").
std::vector<std::string> top_level_entries(const fs::path& dir) {
  std::vector<std::string> out;
  bool manifest = false;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name == kManifestName) {
      manifest = true;
    } else {
      out.push_back(name);
    }
  }
  std::sort(out.begin(), out.end());
  if (manifest) out.emplace_back(kManifestName);
  return out;
}

}  // namespace

OutputFolder::OutputFolder(std::filesystem::path dir, bool replace, const std::filesystem::path& also_written)
    : dir_(std::move(dir)), replace_(replace) {
  if (!also_written.empty()) {
    std::error_code ec_file, ec_dir;
    const fs::path file = fs::weakly_canonical(also_written, ec_file);
    const fs::path rel = file.lexically_relative(fs::weakly_canonical(dir_, ec_dir));
    if (!ec_file && !ec_dir && !rel.empty() && *rel.begin() != "..") claimed_ = rel.generic_string();
  }
  check();
}

OutputFolder::~OutputFolder() {
  if (!prepared_ || sealed_) return;
  try {
    seal();
  } catch (...) {  // NOLINT(bugprone-empty-catch): the error that unwound here is the one to report
  }
}

void OutputFolder::check() const {
  std::error_code ec;
  const fs::file_status status = fs::status(dir_, ec);
  if (!fs::exists(status)) return;  // made by prepare()
  if (!fs::is_directory(status)) fail(dir_, "the output folder exists and is not a folder");
  std::vector<std::string> entries = top_level_entries(dir_);
  std::erase(entries, claimed_);
  if (entries.empty()) return;
  if (!replace_) {
    fail(dir_,
         "the output folder is not empty (it holds " + some_of(entries) +
             "); pass --force to replace what an earlier afmpc run wrote there, or choose another --out");
  }
  const Inventory inv = scan(dir_, claimed_);
  if (!inv.unrecorded.empty()) {
    fail(dir_, "the output folder holds files afmpc did not write there (" + some_of(inv.unrecorded) + ")" +
                   (inv.has_manifest ? "" : " and no " + std::string(kManifestName)) +
                   "; afmpc replaces only the files its " + kManifestName +
                   " lists: move the others away or choose another --out");
  }
}

void OutputFolder::prepare() {
  check();
  std::error_code ec;
  if (fs::exists(dir_, ec)) {
    Inventory inv = scan(dir_, claimed_);
    for (const std::string& rel : inv.recorded) {
      if (!fs::remove(dir_ / rel, ec) && ec)
        fail(dir_ / rel, "cannot remove the earlier result: " + ec.message());
    }
    // The recorded folders that are now empty, deepest first ("E1/" after "E1/plots/").
    std::sort(inv.folders.rbegin(), inv.folders.rend());
    for (const std::string& rel : inv.folders) {
      if (inv.listed.count(rel) != 0 && fs::is_empty(dir_ / rel, ec)) fs::remove(dir_ / rel, ec);
    }
    fs::remove(dir_ / kManifestName, ec);
  }
  fs::create_directories(dir_, ec);
  if (ec) fail(dir_, "cannot create the output folder: " + ec.message());
  prepared_ = true;
}

void OutputFolder::seal() {
  sealed_ = true;
  const Inventory inv = scan(dir_, claimed_);
  std::vector<std::string> paths = inv.recorded;  // every file is new since prepare()
  paths.insert(paths.end(), inv.unrecorded.begin(), inv.unrecorded.end());
  if (!claimed_.empty() && fs::exists(dir_ / claimed_)) paths.push_back(claimed_);
  // The folders that hold a written file (an empty folder the user made is not claimed).
  for (const std::string& folder : inv.folders) {
    if (std::any_of(paths.begin(), paths.end(), [&](const std::string& p) { return p.starts_with(folder); }))
      paths.push_back(folder);
  }
  std::sort(paths.begin(), paths.end());
  std::string text =
      "# The files afmpc wrote into this folder, relative to it. --force (or the default folder of a\n"
      "# command) removes exactly these before new results are written here, and nothing else.\n";
  for (const std::string& p : paths) text += p + "\n";
  io::write_file_atomically(dir_ / kManifestName, text);
}

}  // namespace afmpc::cli
