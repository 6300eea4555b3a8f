// Points the programs' module loaders at the modules this build made, before any test runs (the
// programs otherwise look in the installed folder): a test loads the module the programs ship,
// the way they load it. A variable already set (a test run against other modules) is kept.
#include <cstdlib>

namespace {

[[maybe_unused]] const bool kBuiltModulesNamed = [] {
#ifdef BUILT_CAMERA_FILE_PLUGIN
  setenv("HATCHLIGHT_CAMERA_FILE_PLUGIN", BUILT_CAMERA_FILE_PLUGIN, 0);
#endif
#ifdef BUILT_IMAGE_CODECS_MODULE
  setenv("HATCHLIGHT_IMAGE_CODECS_MODULE", BUILT_IMAGE_CODECS_MODULE, 0);
#endif
  return true;
}();

}  // namespace
