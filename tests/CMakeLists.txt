# One test executable per library; CTest runs them all (gtest_discover_tests gives one CTest test per TEST).
include(GoogleTest)

add_executable(arap_core_tests
  # scene and selection files
  scene_test.cpp
  scene_selector_test.cpp
  selection_io_test.cpp
  vertex_selector_test.cpp
  # mesh io
  atomic_file_test.cpp
  mesh_io_obj_test.cpp
  mesh_io_off_test.cpp
  mesh_io_openmesh_test.cpp
  mesh_io_shared_test.cpp
  mesh_io_write_test.cpp
  mesh_io_materials_test.cpp
  mesh_round_trip_test.cpp
  volume_io_test.cpp
  # inputs found by the fuzz targets (tests/fuzz)
  fuzz_regression_test.cpp
  # solver
  anderson_test.cpp
  bake_test.cpp
  hard_numerics_test.cpp
  constraints_test.cpp
  cotan_weights_test.cpp
  deform_report_test.cpp
  elements_energy_test.cpp
  fill_volume_test.cpp
  region_test.cpp
  rotations_test.cpp
  smoothed_rotations_test.cpp
  solver_test.cpp
  team_size_test.cpp
  volume_solver_test.cpp
)
target_link_libraries(arap_core_tests PRIVATE arap_core GTest::gtest_main)
if(ARAP_HAVE_CHOLMOD)  # Our supernodal factorization against CHOLMOD's, on CHOLMOD's analysis.
  target_sources(arap_core_tests PRIVATE supernodal_cholesky_test.cpp)
  target_include_directories(arap_core_tests SYSTEM PRIVATE ${CHOLMOD_INCLUDE_DIR})
  target_link_libraries(arap_core_tests PRIVATE ${CHOLMOD_LIBRARY})
endif()
# team_size_test.cpp, region_test.cpp and supernodal_cholesky_test.cpp test internal parts of the core (their headers
# come with the parts' include folders), and set OpenMP's thread count.
foreach(part IN ITEMS arap_parallel arap_sparse arap_solver)
  target_include_directories(arap_core_tests PRIVATE $<TARGET_PROPERTY:${part},INTERFACE_INCLUDE_DIRECTORIES>)
  target_compile_definitions(arap_core_tests PRIVATE $<TARGET_PROPERTY:${part},INTERFACE_COMPILE_DEFINITIONS>)
endforeach()
if(OpenMP_CXX_FOUND)
  target_link_libraries(arap_core_tests PRIVATE OpenMP::OpenMP_CXX)
endif()
target_compile_definitions(arap_core_tests PRIVATE
  ARAP_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  ARAP_SHARED_MESHES_DIR="${PROJECT_SOURCE_DIR}/../shared/data/meshes")
arap_target_settings(arap_core_tests)
gtest_discover_tests(arap_core_tests DISCOVERY_TIMEOUT 60)

# The defaults and the convergence test on the demo scenes and the shared meshes (those skipped without them). Each
# test runs thousands of iterations on both cores, so CTest runs them alone: beside another busy test, OpenMP's
# waiting threads would make them several times slower.
add_executable(arap_settling_tests settling_test.cpp)
target_link_libraries(arap_settling_tests PRIVATE arap_core GTest::gtest_main)
target_compile_definitions(arap_settling_tests PRIVATE
  ARAP_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  ARAP_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  ARAP_BENCH_SCENES_DIR="${PROJECT_SOURCE_DIR}/src/bench/scenes"
  ARAP_SHARED_MESHES_DIR="${PROJECT_SOURCE_DIR}/../shared/data/meshes")
arap_target_settings(arap_settling_tests)
gtest_discover_tests(arap_settling_tests DISCOVERY_TIMEOUT 60 PROPERTIES RUN_SERIAL TRUE)

# The `arap` executable, run as a user runs it.
add_executable(arap_cli_tests
  cli_test.cpp
  # typos and their suggestions, `arap help`, the help's layout, the progress printer (src/app/arap_cli)
  cli_usage_test.cpp
  # every refused and warned fixture of tests/data, one test each
  cli_corpus_test.cpp
)
target_link_libraries(arap_cli_tests PRIVATE arap_core arap_cli GTest::gtest_main nlohmann_json::nlohmann_json)
if(ARAP_BUILD_VIEWER)
  target_compile_definitions(arap_cli_tests PRIVATE ARAP_WITH_VIEWER)  # `arap view` exists.
endif()
target_compile_definitions(arap_cli_tests PRIVATE
  ARAP_EXECUTABLE="$<TARGET_FILE:arap>"
  ARAP_README_PATH="${PROJECT_SOURCE_DIR}/docs/cli.md"  # The solver settings' table.
  ARAP_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  ARAP_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  ARAP_SHARED_MESHES_DIR="${PROJECT_SOURCE_DIR}/../shared/data/meshes")
add_dependencies(arap_cli_tests arap)
arap_target_settings(arap_cli_tests)
gtest_discover_tests(arap_cli_tests DISCOVERY_TIMEOUT 60)

# The meshes and scenes in data/ are exactly what the generator writes.
add_test(NAME DemoDataIsReproducible
         COMMAND ${CMAKE_COMMAND} -DGENERATOR=$<TARGET_FILE:arap_make_demo_meshes> -DDATA=${PROJECT_SOURCE_DIR}/data
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/demo_data -P ${CMAKE_CURRENT_SOURCE_DIR}/demo_data_check.cmake)

# cmake --install gives a tree that another project builds against with find_package(arap), and a working `arap`.
# Not in a sanitized build: its static libarap needs the sanitizers' runtime, which a consumer does not link.
if(NOT ARAP_SANITIZE)
  add_test(NAME InstalledTreeBuildsAConsumerAndRuns
           COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/install
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/install_check -DSCENE=${PROJECT_SOURCE_DIR}/data/bar.json
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/install/install_check.cmake)
endif()

# The Python module, with pytest, as a script uses it (tests/python).
if(ARAP_BUILD_PYTHON)
  add_test(NAME PythonModule
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(PythonModule PROPERTIES ENVIRONMENT
    "PYTHONPATH=$<TARGET_FILE_DIR:arap_python>;ARAP_EXECUTABLE=$<TARGET_FILE:arap>;ARAP_DATA_DIR=${PROJECT_SOURCE_DIR}/data")
endif()

# The user documents: the README is a front door of at most 200 lines, every relative link in it and in docs/
# resolves, and its quick start runs as written in a clone of the committed tree with this build linked as `build`.
if(NOT Python3_EXECUTABLE)
  find_package(Python3 COMPONENTS Interpreter REQUIRED)
endif()
add_test(NAME ReadmeIsAFrontDoorOfAtMost200Lines
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_docs.py ${PROJECT_SOURCE_DIR} length)
add_test(NAME DocsLinksPointAtFilesThatExist
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_docs.py ${PROJECT_SOURCE_DIR} links)
add_test(NAME ReadmeQuickStartRunsVerbatim
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs/quick_start_check.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/quick_start)
set_tests_properties(ReadmeQuickStartRunsVerbatim PROPERTIES TIMEOUT 120)

# The README's C++ and Python examples run as written: the C++ block is the body of a program built here against
# libarap (written again at configure time when README.md changes), the Python block runs with the build's module.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/README.md)
set(ARAP_README_EXAMPLE ${CMAKE_CURRENT_BINARY_DIR}/readme_example.cpp)
execute_process(COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/readme_examples.py
                        ${PROJECT_SOURCE_DIR} cpp ${ARAP_README_EXAMPLE} COMMAND_ERROR_IS_FATAL ANY)
add_executable(arap_readme_example ${ARAP_README_EXAMPLE})
target_link_libraries(arap_readme_example PRIVATE arap_core)
arap_target_settings(arap_readme_example)
add_test(NAME ReadmeCppExampleRuns
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/readme_examples.py ${PROJECT_SOURCE_DIR} run
                 $<TARGET_FILE:arap_readme_example> ${CMAKE_CURRENT_BINARY_DIR}/readme_cpp)
if(TARGET arap_python)
  add_test(NAME ReadmePythonExampleRuns
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/readme_examples.py ${PROJECT_SOURCE_DIR}
                   python ${CMAKE_CURRENT_BINARY_DIR}/readme_python)
  set_tests_properties(ReadmePythonExampleRuns PROPERTIES ENVIRONMENT "PYTHONPATH=$<TARGET_FILE_DIR:arap_python>")
endif()

# The benchmark writes docs/performance.md and the README's headline (src/bench/write_results.py), on results
# made by the test.
add_test(NAME BenchmarkWritesItsResultsFiles
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bench/write_results_test.py ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/write_results)

# Every way to settle that the benchmark measures reaches the settled shape on an easy case, in its own time.
if(TARGET arap_bench)
  # With CHOLMOD, the cost of a Newton factorization is measured too.
  set(newton_row "")
  if(ARAP_HAVE_CHOLMOD)
    set(newton_row "[|] Newton: its factorization alone [|] — [|] [0-9]+ [|] [0-9]+ [|] .*")
  endif()
  add_test(NAME BenchmarkCandidatesSettleTheSmallBar COMMAND arap_bench candidates bar:12)
  set_tests_properties(BenchmarkCandidatesSettleTheSmallBar PROPERTIES
    PASS_REGULAR_EXPRESSION "[|] bar-3k [|] lbfgs [|] [0-9]+ [|] [0-9]+ [|] [0-9]+ [|] yes .*${newton_row}[|] coarse 0.1, 2 levels [|] [0-9]+ [|] [0-9]+ [|] [0-9]+ [|] yes "
    FAIL_REGULAR_EXPRESSION "[*][*]no[*][*]")
endif()

# The smoothed-rotations energy is CGAL's SRE_ARAP, iterate for iterate (src/bench/peers/cgal_sre_check.cpp), on
# CGAL's cactus and the other deformation-survey cases with CGAL's α; built with -DARAP_BUILD_CGAL_PEER=ON (CI's
# .ci/cgal-check.sh), skipped without ../shared.
if(TARGET arap_cgal_sre_check)
  foreach(case bar cylinder plane cactus)
    set(stem "${PROJECT_SOURCE_DIR}/../shared/data/meshes/survey_${case}")
    add_test(NAME SmoothedRotationsMatchCgalSreArap_${case}
             COMMAND arap_cgal_sre_check ${stem}.off ${stem}.sel ${stem}.def --iterations 30 --skip-missing)
    set_tests_properties(SmoothedRotationsMatchCgalSreArap_${case} PROPERTIES SKIP_RETURN_CODE 77)
  endforeach()
endif()

# The core must know nothing of GL, windowing, Embree or ImGui.
add_test(NAME CoreIncludesNoGuiHeaders
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/core_include_check.cmake)

# viewer
if(ARAP_BUILD_VIEWER)
  # GL-free viewer logic, the window's key codes and the Embree picker: no display needed.
  add_executable(arap_viewer_tests
    viewer/camera_test.cpp
    viewer/click_pick_test.cpp
    viewer/deformable_mesh_test.cpp
    viewer/gizmo_test.cpp
    viewer/handle_drag_test.cpp
    viewer/input_queue_test.cpp
    viewer/interaction_state_test.cpp
    viewer/interior_owners_test.cpp
    viewer/key_bindings_test.cpp
    viewer/mesh_plane_test.cpp
    viewer/key_codes_test.cpp
    viewer/mesh_files_test.cpp
    viewer/picker_test.cpp
    viewer/revision_test.cpp
    viewer/shader_library_test.cpp
    viewer/side_panel_test.cpp
    viewer/solver_worker_test.cpp
    viewer/surface_appearance_test.cpp
    viewer/vertex_attributes_test.cpp
    viewer/vertex_normals_test.cpp
    viewer/vertex_selection_test.cpp
    viewer/viewer_commands_test.cpp
    viewer/volume_cut_test.cpp
  )
  # The render library for what of it needs no window: the key codes (GLFW for their names), the side panel (ImGui
  # lays it out and hit-tests without a GPU) and the commands' action table.
  target_link_libraries(arap_viewer_tests
    PRIVATE arap_viewer_logic arap_viewer glfw PkgConfig::IMGUI arap_pick GTest::gtest_main)
  target_compile_definitions(arap_viewer_tests PRIVATE ARAP_SHADER_SOURCE_DIR="${PROJECT_SOURCE_DIR}/shaders"
    ARAP_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    ARAP_README_PATH="${PROJECT_SOURCE_DIR}/docs/viewer.md")  # The key table.
  arap_target_settings(arap_viewer_tests)
  gtest_discover_tests(arap_viewer_tests DISCOVERY_TIMEOUT 60)

  # One `arap view` end-to-end test: tests/viewer/SCRIPT.sh run as SCRIPT.sh ARAP [EXTRA...] WORK_DIR, alone (one
  # display, the cores to itself), skipped (exit 77) when Xvfb, xdotool or what the script needs is missing.
  function(add_viewer_e2e_test name script work timeout)
    add_test(NAME ${name}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/viewer/${script}.sh $<TARGET_FILE:arap> ${ARGN}
                     ${CMAKE_CURRENT_BINARY_DIR}/${work})
    set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT ${timeout} RUN_SERIAL TRUE)
  endfunction()

  # `arap view` driven by xdotool under Xvfb; exits 77 (skipped) when Xvfb or xdotool is missing.
  add_viewer_e2e_test(ViewerEndToEnd view_e2e viewer_e2e 90)

  # The viewer under abuse: early input, 1000 keys, pin all, a failed save, a 1 x 1 window, close mid-factorization.
  add_viewer_e2e_test(ViewerUnderAbuse view_abuse_e2e viewer_abuse 240 $<TARGET_FILE:arap_make_demo_meshes>)

  # The viewer draws a mesh's texture: a checker the test writes, and Spot's from ../shared when it is there.
  add_viewer_e2e_test(ViewerDrawsTextures view_texture_e2e viewer_texture 90)

  # Ctrl+S saves an OBJ as the OBJ it was, with its vertices moved, beside it.
  add_viewer_e2e_test(ViewerSavesInTheInputsFormat view_save_e2e viewer_save 60)

  # A handle added on a deformed shape starts where it is drawn (issue 12, defect 2).
  add_viewer_e2e_test(ViewerNewHandleStartsInPlace view_new_handle_e2e viewer_new_handle 90)

  # A click selects only vertices visible at its pixel; markers are selectable where drawn (issue 12, defect 1).
  add_viewer_e2e_test(ViewerPicksOnlyWhatIsVisible view_pick_e2e viewer_pick 90)

  # The panel's messages scroll to the newest one, read back from a screenshot with OCR (issue 12, defect 5).
  add_viewer_e2e_test(ViewerShowsTheNewestMessage view_messages_e2e viewer_messages 60)

  # Typing into a panel field loses no keystroke while frames are slow (issue 12, defect 4).
  add_viewer_e2e_test(ViewerLosesNoKeystroke view_typing_e2e viewer_typing 120 $<TARGET_FILE:arap_make_demo_meshes>)

  # Closing with unsaved changes asks Save / Discard / Cancel (issue 12, defect 3).
  add_viewer_e2e_test(ViewerAsksBeforeLosingEdits view_close_e2e viewer_close 90)

  # Axis views, the orthographic view and framing the selection, judged from screenshots.
  add_viewer_e2e_test(ViewerViewPresets view_presets_e2e viewer_presets 60)

  # The gizmo's arrow and ring, and the typed move (its field found with OCR).
  add_viewer_e2e_test(ViewerGizmoAndTypedMoves view_gizmo_e2e viewer_gizmo 60)

  # 2D mode on data/grid.off: face-on, panning instead of orbiting, W A S D and Q E kept exactly in the plane.
  add_viewer_e2e_test(ViewerEditsAFlatMeshInItsPlane view_planar_e2e viewer_planar 90)

  # 2D mode on a tilted flat grid: the gizmo takes the plane's frame; its arrow and ring keep the mesh in the plane.
  add_viewer_e2e_test(ViewerPlanarGizmoOnATiltedPlane view_planar_gizmo_e2e viewer_planar_gizmo 90)

  # A region painted in region mode, drawn dimmed outside; a handle dragged inside it moves nothing outside.
  add_viewer_e2e_test(ViewerEditsInsideARegion view_region_e2e viewer_region 90)

  # B bakes the shape into the rest pose: edits chain, the scene replays them, undo takes them back.
  add_viewer_e2e_test(ViewerBakesAndUndoes view_bake_e2e viewer_bake 120)

  # The smoothed-rotations energy chosen by a scene: the viewer deforms with it, and the saved scene keeps it.
  add_viewer_e2e_test(ViewerDeformsWithSmoothedRotations view_smoothed_e2e viewer_smoothed 90)

  # A volume of tetrahedra: its boundary drawn, the bar bent by its scene and D, saved as the MEDIT file it was.
  add_viewer_e2e_test(ViewerDeformsAVolume view_volume_e2e viewer_volume 120)

  # A volume cut open by a plane (J): its tetrahedra drawn on the cut, an interior vertex pinned there.
  add_viewer_e2e_test(ViewerCutsAVolumeOpen view_cut_e2e viewer_cut 120)

  # A region painted on a volume takes the inside under it; --fill bends a textured closed surface as a solid.
  add_viewer_e2e_test(ViewerPaintsAndFillsSolids view_solid_e2e viewer_solid 150)

  # Opening another mesh: dropped on the window (XDND), typed, browsed, and the recent list; asking about unsaved edits.
  add_viewer_e2e_test(ViewerOpensMeshes view_open_e2e viewer_open 120)

  # Without a display `arap view` says so and exits 4.
  add_test(NAME ViewerWithoutDisplayExplains
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/viewer/no_display_check.sh $<TARGET_FILE:arap>
                   ${CMAKE_CURRENT_BINARY_DIR}/viewer_no_display)

  # Embree only in src/pick; GL, GLFW and ImGui only in src/viewer, and not in its GL-free logic.
  add_test(NAME ViewerLayering
           COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/viewer/layering_check.cmake)
endif()
