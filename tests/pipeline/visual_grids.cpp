#include "tests/pipeline/visual_grids.h"

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <cassert>
#include <vector>

namespace fvss::test {

pipeline::HeightGrid sample_tile_grid(const pipeline::TileFootprint& tile, int posts,
                                      const std::function<double(double, double)>& height_m) {
  pipeline::HeightGrid grid;
  const double spacing = tile.size_m / (posts - 1);
  grid.window = {tile.origin_x_m - spacing, tile.origin_y_m - spacing, spacing, posts + 2, posts + 2};
  for (int j = 0; j < posts + 2; ++j)
    for (int i = 0; i < posts + 2; ++i)
      grid.heights_m.push_back(static_cast<float>(height_m(grid.window.min_x_m + i * spacing, grid.window.min_y_m + j * spacing)));
  return grid;
}

void write_geographic_rgb_tiff(const std::string& path, double west, double south, double east, double north,
                               int width, int height, const std::function<unsigned(double, double)>& colour,
                               bool with_crs) {
  GDALAllRegister();
  GDALDriver* driver = GetGDALDriverManager()->GetDriverByName("GTiff");
  GDALDataset* dataset = driver->Create(path.c_str(), width, height, 3, GDT_Byte, nullptr);
  assert(dataset);
  double transform[6] = {west, (east - west) / width, 0, north, 0, -(north - south) / height};
  dataset->SetGeoTransform(transform);
  if (with_crs) {
    OGRSpatialReference srs;
    srs.importFromEPSG(4326);
    srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    dataset->SetSpatialRef(&srs);
  }
  std::vector<std::uint8_t> band(static_cast<std::size_t>(width) * height);
  for (int b = 0; b < 3; ++b) {
    for (int r = 0; r < height; ++r)
      for (int c = 0; c < width; ++c) {
        const double lon = west + (c + 0.5) * transform[1], lat = north + (r + 0.5) * transform[5];
        band[static_cast<std::size_t>(r) * width + c] = static_cast<std::uint8_t>(colour(lon, lat) >> (16 - 8 * b));
      }
    const CPLErr written =
        dataset->GetRasterBand(b + 1)->RasterIO(GF_Write, 0, 0, width, height, band.data(), width, height, GDT_Byte, 0, 0);
    assert(written == CE_None);
    (void)written;
  }
  GDALClose(dataset);
}

}  // namespace fvss::test
