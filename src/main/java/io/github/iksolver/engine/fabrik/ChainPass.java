package io.github.iksolver.engine.fabrik;

import io.github.iksolver.engine.goals.GoalSet;
import io.github.iksolver.engine.kinematics.KinematicTree;

/**
 * What FABRIK's fast passes ({@link BallChainFabrik}, {@link HingeChainFabrik}) share: whether a
 * chain qualifies, told once per structure; the two buffers they hand the engine in turn
 * ({@link KinematicTree#writeChainFrames}: the chain keeps the one handed over last, and
 * {@link PassKeeper} may save it to hand it back, while the pass fills the other); and whether
 * the chain is still as the last pass left it, so that a pass starts from its own buffer rather
 * than asking the chain.
 */
public abstract class ChainPass {
    private long fitted = -1;
    private boolean fits;
    private KinematicTree fittedChain;
    /** The chain's revision just after this pass handed it its values. */
    private long passRevision = -1;
    private double[] frames = new double[0];
    private double[] otherFrames = new double[0];

    /**
     * Whether the pass serves {@code chain} toward {@code goals}: one position goal on its one effector, and a
     * structure of its kind.
     */
    final boolean fits(KinematicTree chain, GoalSet goals) {
        if (goals.count() != 1 || goals.get(0).hasOrientation || !goals.get(0).hasPosition
                || goals.get(0).effector != 0) {
            return false;
        }
        if (chain != fittedChain || chain.structureRevision() != fitted) {
            fittedChain = chain;
            fitted = chain.structureRevision();
            fits = chain.size() > 0 && chain.isSerial() && !chain.hasFollowers() && chain.effectorCount() == 1
                    && chain.tipIsTranslationOnly(0)
                    && structureFits(chain);
            passRevision = -1;
            if (fits) {
                int links = fit(chain);
                frames = new double[KinematicTree.FRAME_STRIDE * links];
                otherFrames = new double[KinematicTree.FRAME_STRIDE * links];
            }
        }
        return fits;
    }

    /** Whether the joints of a serial chain with one translation-only tip are of this pass's kind. */
    abstract boolean structureFits(KinematicTree chain);

    /** Makes the per-link constants of a chain that fits; returns its links (a ball counts once). */
    abstract int fit(KinematicTree chain);

    /** The buffer the chain holds from this pass, if the chain is as the pass left it; else null. */
    final double[] left(KinematicTree chain) {
        double[] held = chain.writtenChainFrames();
        return passRevision == chain.revision() ? held : null;
    }

    /** The buffer to fill: not the one the chain holds. */
    final double[] free(KinematicTree chain) {
        return chain.writtenChainFrames() == frames ? otherFrames : frames;
    }

    /** Hands {@code out} to the chain: its values and frames, and the end at {@code (ex, ey, ez)}. */
    final void handOver(KinematicTree chain, double[] out, int links, double ex, double ey, double ez) {
        chain.writeChainFrames(out, links, ex, ey, ez);
        passRevision = chain.revision();
    }
}
