package io.github.iksolver.ik;

import io.github.iksolver.engine.kinematics.KinematicTree;

/**
 * What the engine's own tests reach through the API: the tree a bone's system stands on. The API
 * keeps it package-private so that no user sees engine types; tests of the engine packages, which
 * live beside the classes they test, come here for it.
 */
public final class EngineAccess {
    private EngineAccess() {
    }

    /** @return the engine tree that {@code bone} is a joint of */
    public static KinematicTree chainOf(Bone bone) {
        return bone.chain();
    }
}
