# C++ unit tests of the force laws and the sector geometry (GoogleTest) and the deck tests through build/liggghts
# (pytest, run by CTest, one CTest test per file).

find_package(GTest REQUIRED)
add_executable(test_laws unit/test_laws.cpp)
target_link_libraries(test_laws PRIVATE wetgran_laws GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(test_laws)
add_executable(test_event_correction unit/test_event_correction.cpp)
target_link_libraries(test_event_correction PRIVATE wetgran_laws GTest::gtest_main)
gtest_discover_tests(test_event_correction)
add_executable(test_sector_geometry unit/test_sector_geometry.cpp)
target_link_libraries(test_sector_geometry PRIVATE wetgran_laws GTest::gtest_main)
gtest_discover_tests(test_sector_geometry)
add_executable(test_liquid_migration unit/test_liquid_migration.cpp)
target_link_libraries(test_liquid_migration PRIVATE wetgran_laws GTest::gtest_main)
gtest_discover_tests(test_liquid_migration)
# The fused loop's contact lanes, compiled as the loop is (no FMA contraction, this machine's
# vector units) so that the bit-for-bit test sees the loop's arithmetic.
add_executable(test_contact_block unit/test_contact_block.cpp)
target_link_libraries(test_contact_block PRIVATE wetgran_laws GTest::gtest_main)
target_include_directories(test_contact_block SYSTEM PRIVATE "${LIGGGHTS_INCLUDE_DIR}")
target_compile_options(test_contact_block PRIVATE
    -ffp-contract=off -fno-math-errno $<$<BOOL:${WETGRAN_HAS_MARCH_NATIVE}>:-march=native>)
gtest_discover_tests(test_contact_block)

file(GLOB deck_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/decks/test_*.py")
foreach(test_file IN LISTS deck_tests)
    get_filename_component(name "${test_file}" NAME_WE)
    add_test(NAME decks.${name}
             COMMAND ${WETGRAN_PYTHON} -m pytest -q -p no:cacheprovider "${test_file}"
             WORKING_DIRECTORY "${CMAKE_SOURCE_DIR}")
    set_tests_properties(decks.${name} PROPERTIES
        ENVIRONMENT "WETGRAN_LIGGGHTS=$<TARGET_FILE:liggghts>"
        TIMEOUT 900)
endforeach()
