#include "image/image_codecs.h"

#include <array>
#include <cstdlib>
#include <mutex>

#include <dlfcn.h>
#include <sys/stat.h>

namespace hatchlight::image {
namespace {

constexpr std::size_t kCodecsErrorBytes = 512;
constexpr const char* kShippedBy = "reinstall hatchlight-renderer, which ships it";

std::string dl_error() {
  const char* error = dlerror();
  return error ? error : "unknown dlopen error";
}

// dlopen, the entry and the ABI check. Throws ImageCodecsUnavailable.
const hl_image_codecs& load_codecs(const std::string& path) {
  const std::string which = "image codecs module " + path;
  struct stat info {};
  if (stat(path.c_str(), &info) != 0) {
    throw ImageCodecsUnavailable(which + ": not installed (" + kShippedBy + ")");
  }
  // dlopen's own message names what is missing, e.g. a library imgcodecs needs.
  void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
  if (module == nullptr) throw ImageCodecsUnavailable(which + ": cannot be loaded: " + dl_error());
  auto entry = reinterpret_cast<hl_image_codecs_entry>(dlsym(module, HL_IMAGE_CODECS_ENTRY));
  const hl_image_codecs* table = entry ? entry() : nullptr;
  if (table == nullptr || table->abi_version != HL_IMAGE_CODECS_ABI_VERSION ||
      table->struct_size < sizeof(hl_image_codecs) || !table->read_file || !table->release) {
    const std::string found = entry == nullptr
                                  ? std::string("no ") + HL_IMAGE_CODECS_ENTRY + " symbol"
                              : table == nullptr ? "no table"
                                                 : "ABI " + std::to_string(table->abi_version);
    dlclose(module);
    throw ImageCodecsUnavailable(which + ": not this program's image codecs (" + found +
                                 ", expected ABI " + std::to_string(HL_IMAGE_CODECS_ABI_VERSION) +
                                 "); " + kShippedBy);
  }
  // RTLD_NODELETE keeps the module mapped for the process's life.
  return *table;
}

// Loaded once per path (the first use, from whichever thread: probes load on a worker); a
// failure is not remembered, so a module installed later is found.
const hl_image_codecs& codecs() {
  static std::mutex mutex;
  static std::string loaded_path;
  static const hl_image_codecs* loaded = nullptr;
  const std::string path = image_codecs_path();
  std::lock_guard lock(mutex);
  if (loaded == nullptr || loaded_path != path) {
    loaded = &load_codecs(path);
    loaded_path = path;
  }
  return *loaded;
}

std::shared_ptr<hl_image_buffer> held(const hl_image_codecs& table, hl_image_buffer* buffer) {
  return std::shared_ptr<hl_image_buffer>(buffer, table.release);
}

}  // namespace

std::string image_codecs_path() {
  if (const char* path = std::getenv("HATCHLIGHT_IMAGE_CODECS_MODULE"); path && *path) return path;
  return std::string(HATCHLIGHT_MODULE_DIR) + "/hatchlight-image-codecs.so";
}

DecodedImage read_image_file(const std::string& path, ImageReadMode mode) {
  const hl_image_codecs& table = codecs();
  const hl_image_read_mode read_mode = mode == ImageReadMode::Bgr8    ? HL_IMAGE_READ_BGR8
                                       : mode == ImageReadMode::Grey8 ? HL_IMAGE_READ_GREY8
                                                                      : HL_IMAGE_READ_BGR_DEPTH;
  std::array<char, kCodecsErrorBytes> error{};
  DecodedImage image;
  hl_image_buffer* buffer =
      table.read_file(path.c_str(), read_mode, &image.pixels, error.data(), error.size());
  if (buffer == nullptr) {
    throw std::runtime_error(error[0] ? error.data() : "not an image the codecs read");
  }
  image.holder = held(table, buffer);
  return image;
}

}  // namespace hatchlight::image
