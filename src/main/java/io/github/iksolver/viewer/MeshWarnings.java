package io.github.iksolver.viewer;

import java.util.ArrayList;
import java.util.List;

/**
 * The warnings of one load, at most {@link Mesh#MAX_WARNINGS} kept, so that a hostile file cannot fill the memory with
 * them.
 */
final class MeshWarnings {
    private final List<MeshWarning> kept = new ArrayList<>();
    private int dropped;
    private String lastFile = "";

    void add(MeshWarning.Kind kind, String file, int line, String detail) {
        lastFile = file;
        if (kept.size() < Mesh.MAX_WARNINGS) {
            kept.add(new MeshWarning(kind, file, line, detail));
        } else {
            dropped++;
        }
    }

    /** @return the warnings, with one {@link MeshWarning.Kind#MORE} at the end if some were dropped; unmodifiable */
    List<MeshWarning> list() {
        List<MeshWarning> all = new ArrayList<>(kept);
        if (dropped > 0) {
            all.add(new MeshWarning(MeshWarning.Kind.MORE, lastFile, 0, dropped + " more warnings"));
        }
        return List.copyOf(all);
    }
}
