# Tests of apps: the command line itself (each command's work is tested in its library's tests).
add_test(NAME bumpview_version COMMAND bumpview --version)
set_tests_properties(bumpview_version PROPERTIES PASS_REGULAR_EXPRESSION "^bumpview ${PROJECT_VERSION}\n$")
# `info` on a world with a normal map: the encoding line, empty sections, the normal map's image.
add_test(NAME bumpview_info COMMAND bumpview info ${PROJECT_SOURCE_DIR}/tests/data/conform/stones.x3dv)
set_tests_properties(bumpview_info PROPERTIES PASS_REGULAR_EXPRESSION
  "\nencoding: X3D classic 3\\.3, profile Interchange\n.*\nroutes: \\(none\\)\nbump mapping:\n  Appearance\\.normalMap = ImageTexture \"\\.\\./\\.\\./\\.\\./worlds/textures/stones_normal_height\\.png\"\n$")
# A VRML 2.0 world of the corpus: its version once, the KambiAppearance fields, floats in their
# shortest form (heightMapScale 0.01, not 0.009999999776482582).
add_test(NAME bumpview_info_vrml COMMAND bumpview info
         ${BUMPVIEW_CORPUS_DIR}/cge-demo-models-pre-x3d4/bump_mapping/bump_mapping_on_primitives.wrl)
set_tests_properties(bumpview_info_vrml PROPERTIES PASS_REGULAR_EXPRESSION
  "\nencoding: VRML 2\\.0\n.*\n  KambiAppearance 'App'\\.heightMapScale = 0\\.01\n$")
# A mistyped --method names the closest technique and lists them all.
add_test(NAME bumpview_unknown_method COMMAND bumpview render ${PROJECT_SOURCE_DIR}/worlds/demo.x3dv --method stepp -o unused.png)
set_tests_properties(bumpview_unknown_method PROPERTIES PASS_REGULAR_EXPRESSION
  "^--method: unknown method 'stepp'; did you mean 'steep'\\? \\(methods: none emboss .* castle-steep auto\\)\n")
# `check --parse-only` stops after reading: the out-of-range index that the geometry stage
# reports (tests/hostile/cases.tsv, bad_indices) is not looked for.
add_test(NAME bumpview_check_parse_only COMMAND bumpview check --parse-only
         ${PROJECT_SOURCE_DIR}/tests/hostile/data/bad_indices.wrl)
set_tests_properties(bumpview_check_parse_only PROPERTIES FAIL_REGULAR_EXPRESSION "warning|error")
# A folder argument checks every world under it; a folder without any is an error.
add_test(NAME bumpview_check_folder COMMAND bumpview check ${PROJECT_SOURCE_DIR}/tests/hostile/data)
set_tests_properties(bumpview_check_folder PROPERTIES PASS_REGULAR_EXPRESSION
  "bad_indices\\.wrl:3:12: warning: 'IndexedFaceSet': 'coordIndex' value -7 at position 6 is out of range")
add_test(NAME bumpview_check_empty_folder COMMAND bumpview check ${PROJECT_SOURCE_DIR}/worlds/textures)
set_tests_properties(bumpview_check_empty_folder PROPERTIES PASS_REGULAR_EXPRESSION
  "^bumpview check: error: no world files \\(\\.wrl, \\.x3dv, \\.x3d, gzipped too\\) under '[^']*worlds/textures'\n$")
# A path that does not exist is named in a `bumpview conform: error:` line (it was "<unknown>: error: ...").
add_test(NAME bumpview_conform_missing_path COMMAND bumpview conform ${PROJECT_SOURCE_DIR}/no_such_world.wrl)
set_tests_properties(bumpview_conform_missing_path PROPERTIES PASS_REGULAR_EXPRESSION
  "^bumpview conform: error: path '[^']*no_such_world\\.wrl' does not exist\n$")
# An output that cannot be written is an error that says why.
add_test(NAME bumpview_convert_unwritable COMMAND bumpview convert ${PROJECT_SOURCE_DIR}/tests/data/conform/stones.x3dv
         -o ${CMAKE_CURRENT_BINARY_DIR}/no_such_folder/stones.x3d)
set_tests_properties(bumpview_convert_unwritable PROPERTIES PASS_REGULAR_EXPRESSION
  "^bumpview convert: error: cannot write '[^']*no_such_folder/stones\\.x3d': No such file or directory\n$")
# A diagnostic without a source location (here the output image) is named after the command
# (it printed as "<unknown>: error: ...").
add_test(NAME bumpview_render_unwritable COMMAND bumpview render ${PROJECT_SOURCE_DIR}/tests/data/conform/stones.x3dv
         --size 16x16 -o ${CMAKE_CURRENT_BINARY_DIR}/no_such_folder/stones.png)
set_tests_properties(bumpview_render_unwritable PROPERTIES PASS_REGULAR_EXPRESSION
  "bumpview render: error: cannot write image '[^']*no_such_folder/stones\\.png': ")
# OpenImageIO is a module loaded on first use (spec/imaging.md, "Loading OpenImageIO"): without it,
# images fail with the reason, and the programs do not link it.
add_test(NAME bumpview_render_without_image_module COMMAND bumpview render
         ${PROJECT_SOURCE_DIR}/tests/data/conform/stones.x3dv --size 16x16 -o ${CMAKE_CURRENT_BINARY_DIR}/unwritten.png)
set_tests_properties(bumpview_render_without_image_module PROPERTIES
  ENVIRONMENT "BUMPVIEW_OIIO_MODULE=${CMAKE_CURRENT_BINARY_DIR}/no_such_module.so"
  PASS_REGULAR_EXPRESSION "warning: cannot load any url of 'ImageTexture', the shape is drawn untextured; cannot read image '[^']*stones_color\\.png': the image library cannot be loaded \\([^)]*no_such_module\\.so[^)]*\\).*bumpview render: error: cannot write image '[^']*unwritten\\.png': the image library cannot be loaded")
add_test(NAME bumpview_links_no_openimageio COMMAND sh -c "! ldd \"$1\" | grep -i openimageio" sh $<TARGET_FILE:bumpview>)
# OSMesa is loaded when the first context is made (spec/rendering.md, "Loading OSMesa"): without it a
# command that draws fails with the reason, and the programs do not link it (nor LLVM behind it).
add_test(NAME bumpview_render_without_osmesa COMMAND sh -c "\"$@\" 2>&1; echo \"exit $?\"" sh $<TARGET_FILE:bumpview> render
         ${PROJECT_SOURCE_DIR}/tests/data/conform/stones.x3dv --size 16x16 -o ${CMAKE_CURRENT_BINARY_DIR}/unwritten.png)
set_tests_properties(bumpview_render_without_osmesa PROPERTIES
  ENVIRONMENT "BUMPVIEW_OSMESA_LIBRARY=${CMAKE_CURRENT_BINARY_DIR}/no_such_osmesa.so"
  PASS_REGULAR_EXPRESSION "^bumpview render: error: cannot load OSMesa \\([^)]*no_such_osmesa\\.so: cannot open shared object file[^)]*\\)\nexit 1\n$")
add_test(NAME bumpview_links_no_osmesa COMMAND sh -c "! ldd \"$1\" | grep -i -e osmesa -e llvm" sh $<TARGET_FILE:bumpview>)
# `convert` into another folder rewrites relative URLs (spec/nodes.md, "Conversion"): the output
# finds its textures, EXTERNPROTO files and Inlines, which `check` would report missing.
set(convert_urls ${CMAKE_CURRENT_BINARY_DIR}/convert_urls)
file(MAKE_DIRECTORY ${convert_urls})
set(leaf_world ${BUMPVIEW_CORPUS_DIR}/cge-demo-models-pre-x3d4/bump_mapping/bump_mapping_leaf_test.wrl)
set(prototype_world ${BUMPVIEW_CORPUS_DIR}/cge-demo-models/prototypes/relative_urls_test/base.x3dv)
add_test(NAME bumpview_convert_urls_leaf COMMAND bumpview convert ${leaf_world} -o ${convert_urls}/leaf.x3d)
add_test(NAME bumpview_convert_urls_prototypes COMMAND bumpview convert ${prototype_world} -o ${convert_urls}/base.x3dv)
add_test(NAME bumpview_convert_urls_kept COMMAND bumpview convert --keep-urls ${leaf_world} -o ${convert_urls}/kept.x3dv)
set_tests_properties(bumpview_convert_urls_leaf PROPERTIES FIXTURES_SETUP convert_urls_leaf)
set_tests_properties(bumpview_convert_urls_prototypes PROPERTIES FIXTURES_SETUP convert_urls_prototypes)
set_tests_properties(bumpview_convert_urls_kept PROPERTIES FIXTURES_SETUP convert_urls_kept)
# The leaf world's one warning is its EXTERNPROTO KambiAppearance falling back to the built-in node.
add_test(NAME bumpview_convert_urls_leaf_check COMMAND bumpview check ${convert_urls}/leaf.x3d)
set_tests_properties(bumpview_convert_urls_leaf_check PROPERTIES FIXTURES_REQUIRED convert_urls_leaf
  FAIL_REGULAR_EXPRESSION "cannot (load|open)|error")
add_test(NAME bumpview_convert_urls_prototypes_check COMMAND bumpview check ${convert_urls}/base.x3dv)
set_tests_properties(bumpview_convert_urls_prototypes_check PROPERTIES FIXTURES_REQUIRED convert_urls_prototypes
  FAIL_REGULAR_EXPRESSION "warning|error")
# --keep-urls writes them as read: from the other folder the textures are missing.
add_test(NAME bumpview_convert_urls_kept_check COMMAND bumpview check ${convert_urls}/kept.x3dv)
set_tests_properties(bumpview_convert_urls_kept_check PROPERTIES FIXTURES_REQUIRED convert_urls_kept
  PASS_REGULAR_EXPRESSION "kept\\.x3dv:[0-9]+:[0-9]+: warning: cannot load any url of 'ImageTexture', the shape is drawn untextured; cannot read image '[^']*/convert_urls/\\.\\./textures/leaf\\.png'")
