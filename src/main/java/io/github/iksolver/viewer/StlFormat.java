package io.github.iksolver.viewer;

import io.github.iksolver.viewer.arrays.FloatList;
import io.github.iksolver.viewer.files.ModelFiles;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;

/** STL, binary or ASCII (see {@link StlParser}); at most {@link Mesh#MAX_FILE_BYTES} bytes. */
final class StlFormat implements MeshFormat {
    @Override
    public List<String> extensions() {
        return List.of("stl");
    }

    @Override
    public Mesh read(Path file, Path folder) throws IOException {
        ModelFiles.Contents contents;
        try {
            contents = ModelFiles.readReusing(file, Mesh.MAX_FILE_BYTES);
        } catch (ModelFiles.TooLargeException e) {
            throw new StlFormatException(file.toString(), Mesh.MAX_FILE_BYTES, 0,
                    "the file is larger than the limit of "
                    + Mesh.MAX_FILE_BYTES + " bytes");
        }
        MeshWarnings warnings = new MeshWarnings();
        FloatList soup = StlParser.parse(contents.bytes(), contents.length(), file.toString(), warnings);
        return Mesh.ofTriangleSoup(file.toString(), soup, warnings);
    }
}
