# One place for every third-party lookup, so the targets below only name imported targets.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(glm REQUIRED)
# Registration (h-reg): network adjustment, kd-trees, threads for ICP, report image. Before the fuzz
# return because scantag_core links them privately in every build.
find_package(Ceres 2 REQUIRED)
find_package(nanoflann REQUIRED)
find_package(TBB REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
# The project file (core/project): SQLite through its C API, point chunks through zstd.
find_package(SQLite3 REQUIRED)
find_package(zstd REQUIRED CONFIG)
if(SCANTAG_FUZZ)
  return() # core and the fuzz targets need nothing more
endif()

# PCL's config finds VTK, whose GUISupportQt module drags in Qt5; Qt5 and Qt6 would both define the
# versionless Qt::Core. We only use Qt6:: names, so neither may create versionless targets.
set(QT_NO_CREATE_VERSIONLESS_TARGETS ON)

# PCL: per component only. Its config appends every VTK module (including the Qt5-built
# VTK::GUISupportQt) to pcl_* interfaces, so we strip those before anything links them.
find_package(PCL 1.13 REQUIRED COMPONENTS common io filters segmentation registration sample_consensus kdtree search features octree)
foreach(t pcl_common pcl_io pcl_2d pcl_filters pcl_features pcl_segmentation pcl_registration
          pcl_sample_consensus pcl_kdtree pcl_search pcl_octree pcl_geometry pcl_ml)
  if(TARGET ${t})
    get_target_property(libs ${t} INTERFACE_LINK_LIBRARIES)
    if(libs)
      list(FILTER libs EXCLUDE REGEX "GUISupportQt|Qt5")
      set_target_properties(${t} PROPERTIES INTERFACE_LINK_LIBRARIES "${libs}")
    endif()
  endif()
endforeach()

if(SCANTAG_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Test)
  # Never VTK::GUISupportQt: Debian builds it against Qt5.
  find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel CommonColor RenderingCore
               RenderingOpenGL2 RenderingFreeType InteractionStyle FiltersSources)
else()
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Test)
endif()

if(SCANTAG_BUILD_TESTS)
  find_package(GTest REQUIRED)
  find_package(benchmark QUIET)
endif()
