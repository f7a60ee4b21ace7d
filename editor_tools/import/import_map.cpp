#include "import/import_map.h"

#include "import/image_import.h"
#include "import/import_text.h"
#include "import/ldtk_import.h"
#include "import/movingai_import.h"
#include "import/ros_import.h"
#include "import/tiled_import.h"

namespace sgrl::tools {

namespace {

Result<ImportedMap> importByExtension(const std::string& path, const ImportOptions& options) {
  const std::string extension = detail::lowerExtension(path);
  if (extension == ".map") return importMovingAiMap(path);
  if (extension == ".png" || extension == ".pgm" || extension == ".bmp")
    return importImageMap(path, options.imageThreshold);
  if (extension == ".yaml" || extension == ".yml") return importRosMap(path);
  if (extension == ".tmj" || extension == ".json") return importTiledJson(path, options);
  if (extension == ".tmx") return importTiledTmx(path, options);
  if (extension == ".ldtk") return importLdtk(path, options);
  return detail::importError(path, "extension",
                             "unknown map format " + detail::quoted(extension) +
                                 "; expected .map, .png, .pgm, .bmp, .yaml, .yml, .tmj, .json, .tmx or .ldtk");
}

}  // namespace

Result<ImportedMap> importTiledJson(const std::string& path, const ImportOptions& options) {
  auto text = detail::readWholeFile(path);
  if (!text) return text.error();
  return parseTiledJsonMap(*text, path, options);
}

Result<ImportedMap> importTiledTmx(const std::string& path, const ImportOptions& options) {
  auto text = detail::readWholeFile(path);
  if (!text) return text.error();
  return parseTiledTmxMap(*text, path, options);
}

Result<ImportedMap> importMap(const std::string& path, const ImportOptions& options) {
  if (options.downsampleFactor < 1)
    return detail::importError(path, "option downsampleFactor",
                               std::to_string(options.downsampleFactor) + " is not valid; expected an integer >= 1");
  auto imported = importByExtension(path, options);
  if (!imported) return imported;
  if (options.downsampleFactor > 1)
    imported->grid = downsample(imported->grid, options.downsampleFactor, options.downsamplePolicy);
  return imported;
}

}  // namespace sgrl::tools
