# gis/: GIS exports of plans and simulated runs (GeoJSON, KML). On top of
# compiler/ and executor/ (a lawnmower's track is the executor's cost-model
# path; tracks come from the simulator); nothing else depends on it but cli/.
biimaps_library(biimaps_gis
  geo_export.cc
)
target_link_libraries(biimaps_gis PUBLIC biimaps_compiler biimaps_executor
  biimaps_sim PRIVATE nlohmann_json::nlohmann_json)
