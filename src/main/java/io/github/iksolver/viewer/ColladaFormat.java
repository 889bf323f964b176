package io.github.iksolver.viewer;

import io.github.iksolver.viewer.collada.ColladaException;
import io.github.iksolver.viewer.collada.ColladaMesh;
import io.github.iksolver.viewer.collada.ColladaReader;
import io.github.iksolver.viewer.collada.ColladaWarning;
import io.github.iksolver.viewer.files.ModelFiles;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;

/**
 * COLLADA ({@code .dae}), read by {@link ColladaReader}: its visual scene as one mesh, each face in
 * its material's colour; at most {@link Mesh#MAX_FILE_BYTES} bytes. A file names no other file
 * that is read.
 */
final class ColladaFormat implements MeshFormat {
    @Override
    public List<String> extensions() {
        return List.of("dae");
    }

    @Override
    public Mesh read(Path file, Path folder) throws IOException {
        String name = file.toString();
        ModelFiles.Contents contents;
        try {
            contents = ModelFiles.readReusing(file, Mesh.MAX_FILE_BYTES);
        } catch (ModelFiles.TooLargeException e) {
            throw new ColladaFormatException(name, "", 0, "the file is larger than the limit of "
                    + Mesh.MAX_FILE_BYTES + " bytes");
        }
        MeshWarnings warnings = new MeshWarnings();
        ColladaMesh read;
        try {
            read = ColladaReader.read(contents.bytes(), contents.length(), warning -> warnings.add(
                    kind(warning.kind()), name, warning.line(), warning.detail()));
        } catch (ColladaException e) {
            throw new ColladaFormatException(name, e.element(), e.line(), e.getMessage());
        }
        return of(name, read, warnings);
    }

    private static MeshWarning.Kind kind(ColladaWarning.Kind kind) {
        return switch (kind) {
            case TEXTURE -> MeshWarning.Kind.TEXTURE_NOT_DRAWN;
            case NOT_DRAWN -> MeshWarning.Kind.ELEMENT_NOT_DRAWN;
            case DEGENERATE_FACE -> MeshWarning.Kind.DEGENERATE_FACE;
            case NON_FINITE_POSITION -> MeshWarning.Kind.FACE_WITH_NON_FINITE_VERTEX;
            case NON_FINITE_NORMAL -> MeshWarning.Kind.NON_FINITE_NORMAL;
        };
    }

    /** The mesh of what was read: a run of faces for each change of material, flat where no normal is given. */
    static Mesh of(String name, ColladaMesh read, MeshWarnings warnings) {
        ObjParser faces = new ObjParser(name, read.positions(), read.normals(), read.cornerPositions(),
                read.cornerNormals(), read.faceStarts(), warnings);
        MaterialLibrary materials = new MaterialLibrary();
        for (int m = 0; m < read.materialNames().size(); m++) {
            faces.materialNames.add(read.materialNames().get(m));
            float[] colour = read.materialColours().get(m);
            if (colour != null) {
                materials.put(read.materialNames().get(m), colour);
            }
        }
        int material = Integer.MIN_VALUE;
        for (int face = 0; face < read.faceMaterials().size(); face++) {
            if (read.faceMaterials().get(face) != material) {
                material = read.faceMaterials().get(face);
                faces.runStarts.add(face);
                faces.runMaterials.add(material);
                faces.runSmoothing.add(0);
            }
        }
        return Mesh.ofIndexedFaces(name, faces, materials, warnings);
    }
}
