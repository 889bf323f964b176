package io.github.iksolver.engine.kinematics;

import static io.github.iksolver.engine.kinematics.KinematicTree.BALL;
import static io.github.iksolver.engine.kinematics.KinematicTree.CONTINUOUS;
import static io.github.iksolver.engine.kinematics.KinematicTree.FRAME_STRIDE;

/**
 * The FABRIK hand-over's second half: a fast pass ({@code BallChainFabrik}, {@code HingeChainFabrik})
 * hands the tree its links' frames and values as it computed them
 * ({@link KinematicTree#writeChainFrames}), and the tree copies them into its caches only when
 * they are first read: the frames (with a revolute joint's world axis) and the values (an angle
 * from its cosine and sine, a ball's rotation vector from its quaternion), here.
 */
final class ChainFrameHandover {
    private ChainFrameHandover() {
    }

    /** Copies the frames handed over into the frame caches, a revolute joint's world axis with them. */
    static void copyWrittenFrames(KinematicTree tree) {
        double[] frames = tree.writtenFrames;
        tree.framesPending = false;
        int fo = 0;
        for (int j = 0; j < tree.size; fo += FRAME_STRIDE) {
            int links = tree.type[j] == BALL ? 3 : 1;
            for (int k = 0; k < links; k++) {
                int slot = j + k;
                tree.position[3 * slot] = frames[fo + 9];
                tree.position[3 * slot + 1] = frames[fo + 10];
                tree.position[3 * slot + 2] = frames[fo + 11];
                if (k == links - 1) {
                    System.arraycopy(frames, fo, tree.rotation, 9 * slot, 9);
                } else if (fo == 0) {
                    System.arraycopy(KinematicTree.IDENTITY, 0, tree.rotation, 9 * slot, 9);
                } else {
                    System.arraycopy(frames, fo - FRAME_STRIDE, tree.rotation, 9 * slot, 9);
                }
            }
            if (links == 1) {
                // The rotation about the axis leaves it: the world axis is the rotated frame's.
                double[] axis = tree.axis;
                for (int row = 0; row < 3; row++) {
                    tree.worldAxis[3 * j + row] = frames[fo + 3 * row] * axis[3 * j]
                            + frames[fo + 3 * row + 1] * axis[3 * j + 1] + frames[fo + 3 * row + 2] * axis[3 * j + 2];
                }
            }
            j += links;
        }
    }

    /** Copies the values handed over: a revolute joint's angle, a ball's rotation vector from its quaternion. */
    static void copyWrittenValues(KinematicTree tree) {
        double[] frames = tree.writtenFrames;
        tree.valuesPending = false;
        int fo = 0;
        for (int j = 0; j < tree.size; fo += FRAME_STRIDE) {
            if (tree.type[j] == BALL) {
                BallRotation.fromQuaternion(frames[fo + 12], frames[fo + 13], frames[fo + 14], frames[fo + 15],
                        tree.value, j);
                j += 3;
            } else {
                // Clamped as well: the arctangent of a limit's cosine and sine is the limit to an ulp.
                double angle = Arctangent.atan2(frames[fo + 13], frames[fo + 12]);
                tree.value[j] = tree.type[j] == CONTINUOUS ? KinematicTree.wrap(angle)
                        : Math.max(tree.minimum[j], Math.min(tree.maximum[j], angle));
                j++;
            }
        }
    }
}
