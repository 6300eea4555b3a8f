#include "scene/model_import_child.h"

#include <stdlib.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <new>

#include <spdlog/spdlog.h>

#include "image/image_files.h"
#include "scene/content_hash.h"
#include "scene/model_loading.h"

namespace hatchlight::scene {
namespace {

std::mutex isolation_mutex;
std::optional<ModelImportIsolation> isolation_setting;

// The child's own message ("truncated: ...") from the last line that carries the prefix.
std::optional<std::string> child_error_message(const std::string& stderr_text) {
  const std::size_t at = stderr_text.rfind(kImportChildErrorPrefix);
  if (at == std::string::npos || (at > 0 && stderr_text[at - 1] != '\n')) return std::nullopt;
  std::string message = stderr_text.substr(at + std::strlen(kImportChildErrorPrefix));
  message = message.substr(0, message.find('\n'));
  if (message.empty()) return std::nullopt;
  return message;
}

// A folder only this process can read, removed with what the child left in it.
class PrivateFolder {
 public:
  PrivateFolder() {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "hatchlight-import-XXXXXX").string();
    if (::mkdtemp(pattern.data()) != nullptr) path_ = pattern;
  }
  ~PrivateFolder() {
    std::error_code error;
    if (!path_.empty()) std::filesystem::remove_all(path_, error);
  }
  PrivateFolder(const PrivateFolder&) = delete;
  PrivateFolder& operator=(const PrivateFolder&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace

ModelImportIsolation isolation_for(const std::string& executable, const ModelLimits& limits) {
  ModelImportIsolation isolation;
  isolation.executable = executable;
  isolation.limits.address_space_bytes = std::max<std::uint64_t>(
      std::uint64_t(2) << 30, 3 * (limits.max_file_bytes + limits.max_bytes));
  return isolation;
}

void set_model_import_isolation(std::optional<ModelImportIsolation> isolation) {
  std::lock_guard lock(isolation_mutex);
  isolation_setting = std::move(isolation);
}

std::optional<ModelImportIsolation> model_import_isolation() {
  std::lock_guard lock(isolation_mutex);
  return isolation_setting;
}

std::vector<std::string> model_import_child_argv(const std::string& executable,
                                                 const std::string& model_path,
                                                 const std::string& out_file,
                                                 std::uint64_t model_hash,
                                                 const ModelLimits& limits) {
  char hex[17];
  return {executable,
          "import-model",
          "--file",
          model_path,
          "--out",
          out_file,
          "--hash",
          std::string(hash_hex(model_hash, hex)),
          "--max-file-bytes",
          std::to_string(limits.max_file_bytes),
          "--max-triangles",
          std::to_string(limits.max_triangles),
          "--max-bytes",
          std::to_string(limits.max_bytes)};
}

control::Result<CachedModel, std::string> prepare_model_isolated(
    const std::string& model_path, const std::string& cache_file, std::uint64_t model_hash,
    const ModelLimits& limits, const ModelImportIsolation& isolation) {
  std::optional<PrivateFolder> folder;
  std::string out_file = cache_file;
  if (out_file.empty()) {
    folder.emplace();
    if (folder->path().empty()) return std::string("no private temporary folder for the import");
    out_file = (std::filesystem::path(folder->path()) / "model.mesh").string();
  } else {
    std::error_code error;
    std::filesystem::create_directories(std::filesystem::path(out_file).parent_path(), error);
  }
  const util::ChildOutcome outcome = util::run_child_process(
      model_import_child_argv(isolation.executable, model_path, out_file, model_hash, limits),
      isolation.limits);
  if (!outcome.limits_set) {
    static std::once_flag warned;
    std::call_once(warned, [] {
      spdlog::warn(
          "model import: the importer's memory and CPU limits could not be set (prlimit refused, "
          "e.g. by SystemCallFilter=~@resources); its wall-clock limit still applies");
    });
  }
  if (outcome.end != util::ChildOutcome::End::Exited || outcome.exit_code != 0) {
    if (outcome.end == util::ChildOutcome::End::Exited && outcome.exit_code == 1) {
      if (std::optional<std::string> message = child_error_message(outcome.stderr_text)) {
        return *message;
      }
    }
    return describe_child_failure(outcome, isolation.limits, "the importer");
  }
  auto model = read_prepared_model_file(out_file, model_hash, limits);
  if (!model) {
    std::error_code error;
    std::filesystem::remove(out_file, error);  // not left for the next start to trip on
    return "the importer wrote a bad result (" + model.error() + ")";
  }
  return model;
}

int run_model_import_child(const std::string& model_path, const std::string& out_file,
                           std::uint64_t model_hash, const ModelLimits& limits) {
  auto fail = [](const std::string& message) {
    std::fprintf(stderr, "\n%s%s\n", kImportChildErrorPrefix, message.c_str());
    return 1;
  };
  try {
    auto prepared = prepare_model_in_process(model_path, limits);
    if (!prepared) return fail(prepared.error());
    if (prepared.value().sources.front().content_hash != model_hash) {
      return fail("the file changed while it was being read; try again");
    }
    image::write_file_atomically(out_file, encode_cached_model(prepared.value()));
    return 0;
  } catch (const std::bad_alloc&) {
    return util::kChildOutOfMemoryStatus;
  } catch (const std::exception& error) {
    return fail(error.what());
  }
}

}  // namespace hatchlight::scene
