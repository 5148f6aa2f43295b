# Sourced by the benchmark scripts: which file and name a mesh argument stands for.
#
#   benchmark_mesh MESH OUT_DIR BUILD_DIR    sets $file and $name
#
# 1e4, 1e5, 1e6 and 4e6 are the generator's benchmark meshes (written once into OUT_DIR by
# BUILD_DIR/bin/ElasticQuadWriteMesh); anything else is a mesh file, named by its base name.
benchmark_mesh() {
  local mesh=$1 out=$2 build=$3
  case $mesh in
    1e4 | 1e5 | 1e6 | 4e6)
      file=$out/bench_$mesh.vtp
      [[ -s $file ]] || "$build/bin/ElasticQuadWriteMesh" "$mesh" "$file"
      name=bench_$mesh
      ;;
    *)
      file=$mesh
      name=$(basename "$mesh" .vtp)
      ;;
  esac
}
