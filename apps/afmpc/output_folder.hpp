#pragma once
// The output folder of `run`, `reproduce` and `montecarlo`: results never land beside stale files
// of an earlier run, and afmpc never deletes a file it did not write.
//
// Every command that writes a folder records the files it wrote in DIR/.afmpc-manifest. A
// folder that exists and is not empty is refused unless the command may replace it (--force, or
// the command's own default folder when --out is not given); replacing removes exactly the
// files of the manifest (and the folders that become empty) and is refused, before anything
// runs, when the folder holds any file the manifest does not list. A sub-folder with its own
// manifest is another command's output (`afmpc run` into results/<scenario> inside the
// `reproduce` folder results/): it is left alone and does not count against the folder.
#include <filesystem>
#include <string>

namespace afmpc::cli {

inline constexpr const char* kManifestName = ".afmpc-manifest";

class OutputFolder {
 public:
  /// Checks `dir` before anything runs; throws io::ConfigError when it is not a folder, is not
  /// empty and `replace` is false, or holds files afmpc did not record writing there.
  /// `also_written` is a file the command writes itself, maybe inside `dir` and before
  /// prepare() (`run --dump-qp`): it is neither a stranger to the folder nor removed.
  OutputFolder(std::filesystem::path dir, bool replace, const std::filesystem::path& also_written = {});
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;
  /// Records what was written when an exception left the writing half-way (errors ignored).
  ~OutputFolder();

  /// Just before writing: checks again, removes the files of the earlier run, creates the folder.
  void prepare();
  /// After the last file is written: lists every file of the folder in the manifest.
  void seal();

  [[nodiscard]] const std::filesystem::path& path() const noexcept { return dir_; }

 private:
  void check() const;
  std::filesystem::path dir_;
  bool replace_;
  std::string claimed_;  ///< also_written relative to dir_, or "" when outside it
  bool prepared_ = false;
  bool sealed_ = false;
};

/// The help text of the --force flag, and the note on default folders, for every command.
inline constexpr const char* kForceHelp =
    "Replace what an earlier afmpc run wrote in the --out folder: the files its .afmpc-manifest lists "
    "(a folder with other files is refused). Without --out, the default folder is replaced so anyway";

}  // namespace afmpc::cli
