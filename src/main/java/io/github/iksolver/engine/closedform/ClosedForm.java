package io.github.iksolver.engine.closedform;

import io.github.iksolver.engine.kinematics.KinematicTree;

/**
 * An arm family's closed-form inverse kinematics, fitted to one chain: every solution of a full
 * pose at once. A new family is a new class of this interface, listed in {@link #fit}.
 */
public interface ClosedForm {
    /** The most solutions a family of six revolute joints has. */
    int MOST = 8;
    /**
     * How far from its family's geometry a chain may be (sines of "parallel" axes, the gaps of "meeting" ones, as a
     * share of the reach) and count as exact: its solutions then miss a pose by about that times the reach, far
     * within any tolerance (published URDFs' rounded angles leave 10⁻¹³ or so).
     */
    double EXACT = 1e-11;

    /**
     * Every solution of a full pose.
     *
     * @param rotation the effector's rotation, row-major
     * @param position the effector's position
     * @param out receives the solutions, one angle a joint each in {@code (-π, π]}: at least {@link #MOST} rows
     * @return how many solutions were written; fewer at a singular pose, none out of reach
     */
    int solve(double[] rotation, double[] position, double[][] out);

    /**
     * @return whether the chain is of the family within {@link #EXACT}: its solutions then meet a pose to rounding,
     *     and need no check or polish
     */
    boolean isExact();

    /** @return the closed form of the first family the chain belongs to, or null where it belongs to none */
    static ClosedForm fit(KinematicTree chain) {
        ArmGeometry geometry = ArmGeometry.of(chain);
        if (geometry == null) {
            return null;
        }
        ClosedForm arm = ThreeParallelArm.fit(geometry);
        return arm != null ? arm : SphericalWristArm.fit(geometry);
    }
}
