# The installed package (cmake/package.cmake) used from outside the tree: docs/examples/commstime.
add_test(NAME package.out_of_tree_commstime
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(package.out_of_tree_commstime PROPERTIES TIMEOUT 600)
