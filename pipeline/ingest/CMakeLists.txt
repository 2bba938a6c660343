# GDAL ingest: sources of any format, mosaic, units, voids, frames, detail; it implements the
# elevation surface (pipeline/surface) the build reads.
fvss_room(fvss_ingest FOLDER pipeline/ingest
  SOURCES
    crs_transforms.cpp dem_convert.cpp dted_cells.cpp feature_reader.cpp fractal_detail.cpp fractal_synth.cpp gdal_session.cpp globe_placement.cpp
    aligned_frame.cpp local_frame.cpp mosaic_surface.cpp open_surface.cpp pixel_mapper.cpp raster_probe.cpp raster_warp.cpp
    region_plan.cpp sha256.cpp source_files.cpp source_georef.cpp source_reader.cpp source_sampler.cpp
    source_vrt.cpp vertical_units.cpp void_fill.cpp
  USES fvss_formats fvss_pipeline_common fvss_features
  HEADERS pipeline/surface
  LINKS OpenSSL::Crypto Threads::Threads
  PUBLIC_LINKS GDAL::GDAL)
