# Engine component libraries. Dependencies point down: core <- model <- scene <- collision.
# Each component's sources live in engine/<component>/; public headers in engine/include/mbm/.
# Every component is installed and exported as mbm::<component> (see the top-level
# CMakeLists.txt, which installs the targets listed in the global property MBM_COMPONENTS).

function(mbm_component name)
  cmake_parse_arguments(ARG "" "" "DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(NOT sources)  # a component still being written: headers only
    add_library(mbm_${name} INTERFACE)
    target_include_directories(mbm_${name} INTERFACE
      $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    target_link_libraries(mbm_${name} INTERFACE ${ARG_DEPS})
    target_compile_features(mbm_${name} INTERFACE cxx_std_20)
    set_target_properties(mbm_${name} PROPERTIES EXPORT_NAME ${name})
    set_property(GLOBAL APPEND PROPERTY MBM_COMPONENTS mbm_${name})
    return()
  endif()
  add_library(mbm_${name} STATIC ${sources})
  add_library(mbm::${name} ALIAS mbm_${name})
  target_include_directories(mbm_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/${name})
  target_link_libraries(mbm_${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  mbm_target_options(mbm_${name})
  target_compile_features(mbm_${name} INTERFACE cxx_std_20)  # the headers are C++20
  set_target_properties(mbm_${name} PROPERTIES EXPORT_NAME ${name})
  set_property(GLOBAL APPEND PROPERTY MBM_COMPONENTS mbm_${name})
endfunction()

mbm_component(core DEPS Eigen3::Eigen yaml-cpp PRIVATE_DEPS assimp::assimp)
# Where builtinAssetsDir() looks (paths.cpp): the source tree while it exists, then the
# configured install prefix's share/mbm (a user program linked against the installed library).
target_compile_definitions(mbm_core PRIVATE MBM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                            MBM_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/mbm")

mbm_component(model DEPS mbm_core PRIVATE_DEPS urdfdom::urdfdom_model tinyxml2::tinyxml2)

# OctoMaps in scenes (world.octomap): liboctomap-dev's imported targets (public: the API takes
# octomap::OcTree); zlib (zlib1g-dev) compresses the tree's stream in scene YAML as robowflex does.
find_package(octomap REQUIRED)
find_package(ZLIB REQUIRED)
mbm_component(scene DEPS mbm_model octomap PRIVATE_DEPS ZLIB::ZLIB)

# Convex hulls through qhull (libqhull-dev: the standard, double precision, reentrant libqhull_r).
find_package(Qhull REQUIRED)
mbm_component(fit DEPS mbm_model PRIVATE_DEPS Qhull::qhull_r)

# Bullet in double precision (Debian ships float and float64 builds side by side).
mbm_component(collision DEPS mbm_scene PRIVATE_DEPS PkgConfig::BULLET mbm_fit)
# The sphere layer's AVX2 kernels: engine/collision/sphere_kernel_avx2.cpp alone is built with
# -mavx2 (no FMA: the same rounding as the scalar code), sphere_kernel_avx2f.cpp (single
# precision, 8 states a run) with -mavx2 -mfma; each runs only where the CPU has what it was
# built for (checked at run time). Off, the SSE2 kernel is the widest.
option(MBM_SIMD_AVX2 "Build the AVX2 kernels of the collision sphere layer (x86-64)" ON)
if(MBM_SIMD_AVX2 AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/collision/sphere_kernel_avx2.cpp
                              PROPERTIES COMPILE_OPTIONS "-mavx2;-mno-fma")
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/collision/sphere_kernel_avx2f.cpp
                              PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
  target_compile_definitions(mbm_collision PRIVATE MBM_SPHERE_AVX2)
endif()

mbm_component(ik DEPS mbm_collision)

# OMPL 1.5 (Debian): its CMake config gives OMPL_INCLUDE_DIRS / OMPL_LIBRARIES, no target.
# Installed, the paths are found again by mbmConfig.cmake, which wraps them in mbm::ompl.
mbm_component(planning DEPS mbm_ik)
target_include_directories(mbm_planning SYSTEM PUBLIC "$<BUILD_INTERFACE:${OMPL_INCLUDE_DIRS}>")
target_link_libraries(mbm_planning PUBLIC "$<BUILD_INTERFACE:${OMPL_LIBRARIES}>" $<INSTALL_INTERFACE:mbm::ompl>)

find_package(SQLite3 REQUIRED)
# Reading results (mbm report): statistics (bootstrap intervals, rank tests, the "wrong hypothesis"
# search), results databases of mbm and of OMPL's ompl_benchmark_statistics read through SQLite,
# plots drawn by gnuplot (gnuplot-nox, run as a program: PNG through its cairo terminal and SVG)
# and a self-contained HTML page.
mbm_component(report DEPS mbm_core PRIVATE_DEPS SQLite::SQLite3 nlohmann_json::nlohmann_json)

# The benchmark runner and dataset profiles (whose results types are the report's).
mbm_component(benchmark DEPS mbm_planning mbm_report PRIVATE_DEPS SQLite::SQLite3 nlohmann_json::nlohmann_json)
execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE MBM_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT MBM_GIT_REVISION)
  set(MBM_GIT_REVISION unknown)
endif()
target_compile_definitions(mbm_benchmark PRIVATE MBM_VERSION="${PROJECT_VERSION}" MBM_GIT_REVISION="${MBM_GIT_REVISION}")

# Dataset generation. It writes the manifest with the scene component's YAML helpers.
mbm_component(generate DEPS mbm_planning PRIVATE_DEPS yaml-cpp)
target_include_directories(mbm_generate PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/scene)

# Past one machine: shard outputs merged (mbm merge) and Slurm job arrays of shards (mbm slurm).
mbm_component(cluster DEPS mbm_generate mbm_benchmark PRIVATE_DEPS yaml-cpp nlohmann_json::nlohmann_json)

# Datasets as arrays for learning (mbm export): NPZ through libzip (libzip-dev; NumPy's .npy
# format is written here, a header and the bytes), HDF5 through libhdf5 (libhdf5-dev, its C API).
# Both through pkg-config: Debian's CMake config of libzip 1.7 also wants its zipcmp tool, and
# FindHDF5 wants the C language enabled.
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)
mbm_component(export DEPS mbm_generate PRIVATE_DEPS PkgConfig::LIBZIP PkgConfig::HDF5)

# Pictures without OpenGL: RGBA images, PNG (libpng), animated GIF (giflib), text (stb_truetype
# from Debian's libstb, with the DejaVu Sans of fonts-dejavu-core), image comparison.
find_package(PNG REQUIRED)
find_package(GIF REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
mbm_component(image DEPS mbm_core PRIVATE_DEPS PNG::PNG GIF::GIF PkgConfig::STB)

# The OpenGL renderer (engine/render; the only engine code that calls GL): meshes, cameras, an
# OSMesa offscreen context loaded at run time (dlopen), so that no command but drawing needs it.
# GL entry points come from the context's GetProcAddress: the headers only (libgl-dev,
# libosmesa6-dev), no GL library linked. meshoptimizer (libmeshoptimizer-dev) makes coarser
# versions of large visual meshes, drawn where their detail is below a pixel.
find_package(meshoptimizer REQUIRED)
mbm_component(render DEPS mbm_image PRIVATE_DEPS assimp::assimp meshoptimizer::meshoptimizer ${CMAKE_DL_LIBS})

# Pictures of problems (what `mbm render` draws): robots, scenes, start and goal, paths, contact
# sheets and path frames, on the renderer; collisions from the collision engine.
mbm_component(pictures DEPS mbm_render mbm_planning)

# Sensed scenes (the original's "Octomap Generator"): depth cameras through engine/render's
# depth pass, back-projected into a world-frame cloud and an OctoMap (liboctomap-dev, found above
# for the scene component).
mbm_component(sensing DEPS mbm_render mbm_generate octomap)

# The editor's document model (no GUI): config, scene, queries, variation, undo, saving changed files.
mbm_component(editor DEPS mbm_generate mbm_benchmark mbm_image PRIVATE_DEPS yaml-cpp)
target_include_directories(mbm_editor PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/scene)
