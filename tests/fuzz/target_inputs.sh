# What a fuzz target starts from, for run.sh and long_run.sh (sourced): `fuzz_inputs SOURCE_DIR
# TARGET` sets seed_corpus, the target's seed corpus (tests/fuzz/corpus/NAME: obj for obj_parse, mtl
# for mtl_parse, else the target's own name), and dictionary, the libFuzzer arguments of its
# dictionary (obj.dict for obj_parse and pipeline, mtl.dict for mtl_parse, scene.dict for
# scene_file; none for the others).
# shellcheck shell=bash disable=SC2034  # seed_corpus and dictionary are for the scripts that source this
fuzz_inputs() {
    local source_dir=$1 target=$2
    seed_corpus="$source_dir/tests/fuzz/corpus/${target%_parse}"
    case $target in
        obj_parse | pipeline) dictionary=(-dict="$source_dir/tests/fuzz/obj.dict") ;;
        mtl_parse) dictionary=(-dict="$source_dir/tests/fuzz/mtl.dict") ;;
        scene_file) dictionary=(-dict="$source_dir/tests/fuzz/scene.dict") ;;
        *) dictionary=() ;;
    esac
}
