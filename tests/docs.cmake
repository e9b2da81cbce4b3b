# The documentation's pictures and examples (label docs).
# test_readme_images: the README's pictures in docs/img/ are what tools/readme-images.sh makes
# with the current code, within the golden frames' gate (tests/docs/test_readme_images.sh); the
# lod_crop_*.png there are a record of one change (docs/rendering.md), not made again.
if(TARGET rollreplay AND TARGET rr_render AND TARGET rr_plot)
  add_test(NAME test_readme_images
           COMMAND bash ${RR_SOURCE_DIR}/tests/docs/test_readme_images.sh
                   $<TARGET_FILE:rollreplay> ${CMAKE_BINARY_DIR}/readme_images
           WORKING_DIRECTORY ${RR_SOURCE_DIR})
  set_tests_properties(test_readme_images PROPERTIES LABELS "docs;render" TIMEOUT 300
    ENVIRONMENT "${RR_RENDER_TEST_ENV}")
endif()
# test_docs_examples: every ```sh example of README.md and docs/*.md runs as written, in order,
# each file in a fresh copy of the source tree, and every ```console transcript prints what it
# shows (tests/docs/test_docs_examples.sh; the convention is in README.md). About a dozen short
# renders: label slow, so it runs in the Release build only.
if(TARGET rollreplay)
  add_test(NAME test_docs_examples
           COMMAND bash ${RR_SOURCE_DIR}/tests/docs/test_docs_examples.sh
                   $<TARGET_FILE:rollreplay> ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/docs_examples
           WORKING_DIRECTORY ${RR_SOURCE_DIR})
  set_tests_properties(test_docs_examples PROPERTIES LABELS "docs;slow" TIMEOUT 1200
    ENVIRONMENT "${RR_RENDER_TEST_ENV}")
endif()
