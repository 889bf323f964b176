package io.github.iksolver.engine.kinematics;

/**
 * A revolute joint's value moved by whole turns: the same pose, another number. Where a closed
 * form's angles lie in (-π, π], a solution search compares solutions modulo a turn, and a path
 * follows its joints continuously, they all ask here.
 */
public final class WholeTurns {
    private static final double TURN = 2 * Math.PI;

    private WholeTurns() {
    }

    /** @return whether joint {@code j}'s range is more than a turn: its values repeat, a turn apart */
    public static boolean turnsFreely(KinematicTree chain, int j) {
        return chain.type(j) != KinematicTree.PRISMATIC && !chain.isBall(j)
                && chain.upperLimit(j) - chain.lowerLimit(j) > TURN;
    }

    /**
     * @return {@code value} moved by whole turns to the one nearest {@code reference} within joint {@code j}'s
     *     limits (one turn back toward it where the nearest lies beyond them); {@code value} itself for a joint whose
     *     range is no more than a turn, or where no such value lies within the limits
     */
    public static double nearest(KinematicTree chain, int j, double value, double reference) {
        if (Math.abs(value - reference) <= Math.PI || !turnsFreely(chain, j)) {
            return value;
        }
        double shifted = value + TURN * Math.rint((reference - value) / TURN);
        if (shifted > chain.upperLimit(j)) {
            shifted -= TURN;
        } else if (shifted < chain.lowerLimit(j)) {
            shifted += TURN;
        }
        return shifted >= chain.lowerLimit(j) && shifted <= chain.upperLimit(j) ? shifted : value;
    }

    /**
     * @return {@code value} moved by whole turns into joint {@code j}'s limits where it lies outside them (a
     *     closed form's angle, and limits such as 0.8 to 5.5 rad); unchanged for a slide, or within the limits
     */
    public static double intoLimits(KinematicTree chain, int j, double value) {
        if (chain.type(j) == KinematicTree.PRISMATIC) {
            return value;
        }
        if (value < chain.lowerLimit(j)) {
            return value + TURN * Math.ceil((chain.lowerLimit(j) - value) / TURN);
        }
        if (value > chain.upperLimit(j)) {
            return value - TURN * Math.ceil((value - chain.upperLimit(j)) / TURN);
        }
        return value;
    }

    /** @return {@code a − b}, modulo a turn on a joint whose range is more than a turn: how far apart they are */
    public static double difference(KinematicTree chain, int j, double a, double b) {
        double d = a - b;
        if (Math.abs(d) > Math.PI && turnsFreely(chain, j)) {
            d -= TURN * Math.rint(d / TURN);
        }
        return d;
    }
}
