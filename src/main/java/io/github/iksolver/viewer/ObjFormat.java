package io.github.iksolver.viewer;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;

/** Wavefront OBJ, read by {@link Mesh#load(Path, Path)}. */
final class ObjFormat implements MeshFormat {
    @Override
    public List<String> extensions() {
        return List.of("obj");
    }

    @Override
    public Mesh read(Path file, Path folder) throws IOException {
        return Mesh.load(file, folder);
    }
}
