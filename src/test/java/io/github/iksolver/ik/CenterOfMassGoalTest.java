package io.github.iksolver.ik;

import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Vector3f;
import io.github.iksolver.testing.Biped;
import io.github.iksolver.testing.FiniteDifferences;
import io.github.iksolver.testing.Robots;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.file.Path;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * Goals on the centre of mass of a floating biped whose feet are held: a point, its ground
 * projection, and balance, an inequality that is inactive inside the support polygon and holds the
 * projection at its edge while a hand reaches far out. The centre is checked against the links'
 * masses placed by hand-made forward kinematics of the answer, the polygon by its own corners.
 */
class CenterOfMassGoalTest {
    /** Half a foot's length and width: the support polygon is the feet's rectangles. */
    private static final double HALF_LENGTH = 0.1;
    private static final double HALF_WIDTH = 0.05;

    @TempDir
    Path folder;
    private JointSystem biped;
    private IkSolver solver;
    private double[] start;
    private final double[] position = new double[3];

    @BeforeEach
    void standUp() throws Exception {
        biped = JointSystem.fromUrdf(Biped.write(folder), RobotBase.FLOATING, "pelvis", "left_foot", "right_foot",
                "hand");
        solver = biped.newSolver();
        start = biped.getJointValues();
        // Knees bent a little, as a biped stands: the ankles and hips take it up.
        for (String side : new String[] {"left", "right"}) {
            start[index(side + "_hip_pitch")] = -0.3;
            start[index(side + "_knee")] = 0.6;
            start[index(side + "_ankle_pitch")] = -0.3;
        }
    }

    private int index(String joint) {
        return solver.getJointNames().indexOf(joint);
    }

    /** Both feet held where they stand, at the highest priority. */
    private Goal[] feetHeld() {
        Goal[] goals = new Goal[3];
        for (int k = 0; k < 2; k++) {
            goals[k] = solver.poseGoal(start, k).withTolerances(1e-6, 1e-6);
        }
        return goals;
    }

    /** The corners of both feet's rectangles on the ground, at the start. */
    private double[] feetCorners() {
        double[] corners = new double[16];
        int c = 0;
        for (int k = 0; k < 2; k++) {
            solver.getEndEffectorPosition(start, k, position);
            for (int sx = -1; sx <= 1; sx += 2) {
                for (int sy = -1; sy <= 1; sy += 2) {
                    corners[c++] = position[0] + sx * HALF_LENGTH;
                    corners[c++] = position[1] + sy * HALF_WIDTH;
                }
            }
        }
        return corners;
    }

    /**
     * The centre of mass of an answer from the links' masses at the places forward kinematics puts
     * them: each link's mass at its centre, through {@link JointSystem#getLinkTransform} (floats,
     * so to about 1e-7).
     */
    private double[] centreByHand(double[] values) {
        biped.setJointValues(values);
        String[] links = {"pelvis", "left_thigh", "left_shin", "right_thigh", "right_shin", "torso", "upper_arm",
            "forearm"};
        double[] masses = {10, 3, 2, 3, 2, 15, 2, 1.5};
        double[] centres = {0, 0, 0, 0, 0, -0.2, 0, 0, -0.2, 0, 0, -0.2, 0, 0, -0.2, 0, 0, 0.3, 0, 0, -0.15, 0, 0,
            -0.15};
        double[] sum = new double[3];
        for (int i = 0; i < links.length; i++) {
            var transform = biped.getLinkTransform(links[i]);
            for (int r = 0; r < 3; r++) {
                double world = transform.get(r, 3);
                for (int c = 0; c < 3; c++) {
                    world += transform.get(r, c) * centres[3 * i + c];
                }
                sum[r] += masses[i] * world;
            }
        }
        for (int r = 0; r < 3; r++) {
            sum[r] /= Biped.MASS;
        }
        return sum;
    }

    /** How far (x, y) lies outside the axis-aligned box of the feet's corners: 0 inside. */
    private static double outside(double[] corners, double x, double y) {
        double minX = Double.POSITIVE_INFINITY;
        double maxX = Double.NEGATIVE_INFINITY;
        double minY = Double.POSITIVE_INFINITY;
        double maxY = Double.NEGATIVE_INFINITY;
        for (int i = 0; i < corners.length; i += 2) {
            minX = Math.min(minX, corners[i]);
            maxX = Math.max(maxX, corners[i]);
            minY = Math.min(minY, corners[i + 1]);
            maxY = Math.max(maxY, corners[i + 1]);
        }
        double dx = Math.max(0, Math.max(minX - x, x - maxX));
        double dy = Math.max(0, Math.max(minY - y, y - maxY));
        return Math.hypot(dx, dy);
    }

    private void assertFeetHeld(double[] out) {
        for (int k = 0; k < 2; k++) {
            double[] held = new double[3];
            solver.getEndEffectorPosition(start, k, position);
            solver.getEndEffectorPosition(out, k, held);
            assertArrayEquals(position, held, 1e-6, "foot " + k);
        }
    }

    @Test
    void theMeasuredCentreIsTheMassesMeanWhereverTheBaseStands() {
        double[] values = start.clone();
        values[0] = 0.3;
        values[1] = -0.2;
        values[2] = 0.9;
        values[3] = 0.2;
        values[4] = -0.4;
        values[5] = 1.1;
        values[index("shoulder_pitch")] = -1.2;
        double[] centre = new double[3];
        solver.getCenterOfMass(values, centre);
        // The link transforms are floats: agreement to their precision.
        assertArrayEquals(centreByHand(values), centre, 1e-6);
        assertEquals(Biped.MASS, biped.getMass(), 1e-12);
    }

    @Test
    void theCentresJacobianOnAFloatingBaseIsItsFiniteDifference() {
        double[] values = start.clone();
        values[3] = 2.0;
        values[4] = -2.2;
        values[5] = 0.5;
        biped.setJointValues(values);
        FiniteDifferences.assertJacobian(biped.getCenterOfMassJacobian(), values, solver::getCenterOfMass, 1e-7);
    }

    @Test
    void aPointGoalPutsTheCentreThereWhileTheFeetHold() {
        double[] standing = centreByHand(start);
        solver.setCenterOfMassGoal(CenterOfMassGoal.at(standing[0] + 0.04, standing[1] - 0.03, standing[2] - 0.08)
                .withTolerance(1e-7));
        double[] out = new double[start.length];
        assertEquals(IkSolver.Status.SOLVED, solver.solve(start, feetHeld(), out));
        assertTrue(solver.isCenterOfMassReached());
        assertArrayEquals(new double[] {standing[0] + 0.04, standing[1] - 0.03, standing[2] - 0.08}, centreByHand(out),
                1e-6);
        assertFeetHeld(out);
    }

    @Test
    void aGroundGoalPlacesTheProjectionAndLeavesTheHeightFree() {
        double[] standing = centreByHand(start);
        double[] out = new double[start.length];
        // A height the legs cannot give with the feet where they are: as a point it is missed...
        solver.setCenterOfMassGoal(CenterOfMassGoal.at(standing[0] + 0.05, standing[1], standing[2] + 1));
        assertEquals(IkSolver.Status.BEST_EFFORT, solver.solve(start, feetHeld(), out));
        assertFalse(solver.isCenterOfMassReached());
        // ... over the same ground point it is met, and the height is whatever the legs make it.
        solver.setCenterOfMassGoal(CenterOfMassGoal.over(standing[0] + 0.05, standing[1]).withTolerance(1e-7));
        assertEquals(IkSolver.Status.SOLVED, solver.solve(start, feetHeld(), out));
        double[] centre = centreByHand(out);
        assertEquals(standing[0] + 0.05, centre[0], 1e-6);
        assertEquals(standing[1], centre[1], 1e-6);
        assertFeetHeld(out);
    }

    @Test
    void balanceIsInactiveWhileTheCentreLiesInsideThePolygon() {
        Goal[] goals = feetHeld();
        // A hand goal near the body: the answer's centre stays well inside the feet.
        solver.getEndEffectorPosition(start, 2, position);
        goals[2] = Goal.position(position[0] + 0.1, position[1], position[2] + 0.05).withPriority(1);
        double[] free = new double[start.length];
        assertEquals(IkSolver.Status.SOLVED, solver.solve(start, goals, free));
        double[] centre = centreByHand(free);
        assertEquals(0, outside(feetCorners(), centre[0], centre[1]));

        solver.setCenterOfMassGoal(CenterOfMassGoal.inside(feetCorners()));
        double[] balanced = new double[start.length];
        assertEquals(IkSolver.Status.SOLVED, solver.solve(start, goals, balanced));
        assertTrue(solver.isCenterOfMassReached());
        // Not a pull toward the middle, nor a hold where the centre is: the same answer, to rounding.
        assertArrayEquals(free, balanced, 1e-12);
    }

    @Test
    void balanceHoldsTheCentreAtThePolygonsEdgeWhileAHandReachesFarOut() {
        Goal[] goals = feetHeld();
        solver.getEndEffectorPosition(start, 2, position);
        goals[2] = Goal.position(position[0] + 0.75, position[1], position[2] - 0.35).withPriority(1);
        double[] free = new double[start.length];
        assertEquals(IkSolver.Status.SOLVED, solver.solve(start, goals, free));
        double[] loose = centreByHand(free);
        double[] corners = feetCorners();
        assertTrue(outside(corners, loose[0], loose[1]) > 0.02, "without balance the centre leaves the feet: "
                + loose[0] + ", " + loose[1]);

        solver.setCenterOfMassGoal(CenterOfMassGoal.inside(corners).withTolerance(1e-6));
        double[] balanced = new double[start.length];
        assertEquals(IkSolver.Status.SOLVED, solver.solve(start, goals, balanced));
        assertTrue(solver.isCenterOfMassReached());
        assertTrue(solver.isReached(2), "the hand reaches");
        assertFeetHeld(balanced);
        double[] centre = centreByHand(balanced);
        assertTrue(outside(corners, centre[0], centre[1]) <= 2e-6, "inside: " + centre[0] + ", " + centre[1]);
        // Near the front edge, not pulled back to the middle: the hand's reach takes most of what the polygon gives.
        double frontEdge = Double.NEGATIVE_INFINITY;
        for (int i = 0; i < corners.length; i += 2) {
            frontEdge = Math.max(frontEdge, corners[i]);
        }
        assertTrue(frontEdge - centre[0] < 0.01, "near the front edge " + frontEdge + ": " + centre[0]);
    }

    @Test
    void aBatchWithAGoalOnTheCentreAnswersAsOneByOne() {
        Bone root = new Bone(new Point3Df(0, 0, 0), 1, 0,
                new Vector3f(0, 0, 1));
        Bone middle = new Bone(root, 1, 30, new Vector3f(0, 1, 0));
        Bone end = new Bone(middle, 1, 30, new Vector3f(0, 1, 0));
        new Bone(end, 0.5, 0, new Vector3f(0, 1, 0));
        root.setMass(4);
        middle.setMass(2);
        end.setMass(1);
        JointSystem arm = new JointSystem(root);
        IkSolver armSolver = arm.newSolver();
        armSolver.setCenterOfMassGoal(CenterOfMassGoal.over(0.6, 0.1).withPriority(1));
        int count = 40;
        java.util.Random random = new java.util.Random(7);
        double[][] starts = new double[count][arm.getNumJoints()];
        Goal[] goals = new Goal[count];
        // The arm turns in one vertical plane, so its centre stands over (0.6, 0.1) only with the
        // tip in that plane's direction: goals there, at varied radii and heights.
        double direction = Math.atan2(0.1, 0.6);
        for (int i = 0; i < count; i++) {
            double radius = 0.8 + 0.8 * random.nextDouble();
            // Below the shoulder: the bones' joints bend them down only (0° to 180°).
            goals[i] = Goal.position(radius * Math.cos(direction), radius * Math.sin(direction),
                    -0.2 - 1.3 * random.nextDouble());
        }
        double[][] batch = new double[count][arm.getNumJoints()];
        armSolver.solveAll(starts, goals, batch, 2);
        int balanced = 0;
        for (int i = 0; i < count; i++) {
            double[] out = new double[arm.getNumJoints()];
            armSolver.solve(starts[i], goals[i], out);
            assertArrayEquals(out, batch[i], 0, "goal " + i);
            balanced += armSolver.isCenterOfMassReached() ? 1 : 0;
        }
        assertTrue(balanced > 0 && balanced < count, "some goals leave room for the centre's, some not: " + balanced);
    }

    @Test
    void theMainLoopKeepsTheFeetAndTheBalanceWhileTheHandFollowsItsTarget() {
        biped.setJointValues(start);
        Bone leftFoot = biped.getEndEffector("left_foot");
        Bone rightFoot = biped.getEndEffector("right_foot");
        Bone hand = biped.getEndEffector("hand");
        biped.holdEndEffector(leftFoot);
        biped.holdEndEffector(rightFoot);
        double[] corners = feetCorners();
        biped.setDesiredCenterOfMass(CenterOfMassGoal.inside(corners).withTolerance(1e-6));
        Point3Df handAt = biped.getEndEffectorPos(hand);
        double[][] feet = {footAt(leftFoot), footAt(rightFoot)};
        // Targets one after another, the last far in front: the body leans, the centre stays over the feet.
        double[][] targets = {{0.2, 0, 0.1}, {0.45, -0.1, -0.2}, {0.75, 0, -0.35}};
        for (double[] offset : targets) {
            biped.setDesiredEndEffectorPos(hand, new Point3Df(
                    handAt.getX() + (float) offset[0], handAt.getY() + (float) offset[1],
                    handAt.getZ() + (float) offset[2]));
            int frames = 0;
            while (biped.moveToTarget() != StepStatus.REACHED && frames < 600) {
                frames++;
                // A held goal stays reached: within the system's tolerance, every frame.
                for (int k = 0; k < 2; k++) {
                    double[] now = footAt(k == 0 ? leftFoot : rightFoot);
                    double drift = Math.sqrt(Math.pow(now[0] - feet[k][0], 2) + Math.pow(now[1] - feet[k][1], 2)
                            + Math.pow(now[2] - feet[k][2], 2));
                    assertTrue(drift <= biped.getTolerance() + 1e-6, "a held foot moved " + drift + ", frame "
                            + frames + ", tolerance " + biped.getTolerance());
                }
            }
            assertTrue(frames < 600, "reached in " + frames + " frames");
            assertTrue(biped.getError(hand) <= biped.getTolerance());
            double[] centre = centreByHand(biped.getJointValues());
            assertTrue(outside(corners, centre[0], centre[1]) <= 2e-6, "balanced: " + centre[0] + ", " + centre[1]);
        }
        biped.setMethod(SolverMethod.FABRIK);
        assertThrows(IllegalStateException.class, biped::moveToTarget);
        biped.clearDesiredCenterOfMass();
        assertFalse(biped.getDesiredCenterOfMass().isPresent());
    }

    @Test
    void everyJacobianMethodPursuesTheCentreOfMassAndTheOthersRefuseIt() {
        biped.setDesiredCenterOfMass(CenterOfMassGoal.inside(feetCorners()));
        for (SolverMethod method : SolverMethod.values()) {
            biped.setMethod(method);
            boolean jacobian = method != SolverMethod.CYCLIC_COORDINATE_DESCENT && method != SolverMethod.FABRIK;
            assertEquals(jacobian, method.pursuesCenterOfMass(), method.toString());
            if (!jacobian) {
                double[] before = biped.getJointValues();
                assertThrows(IllegalStateException.class, biped::solve, method.toString());
                assertArrayEquals(before, biped.getJointValues(), method.toString());
            }
        }
    }

    @Test
    void theManualsSolveKeepsTheFeetAndTheBalanceToo() {
        biped.setJointValues(start);
        Bone hand = biped.getEndEffector("hand");
        double[] feet = {footAt(biped.getEndEffector("left_foot"))[1], footAt(biped.getEndEffector("right_foot"))[1]};
        biped.holdEndEffector(biped.getEndEffector("left_foot"));
        biped.holdEndEffector(biped.getEndEffector("right_foot"));
        double[] corners = feetCorners();
        biped.setDesiredCenterOfMass(CenterOfMassGoal.inside(corners).withTolerance(1e-6));
        Point3Df at = biped.getEndEffectorPos(hand);
        biped.setDesiredEndEffectorPos(hand, new Point3Df(at.getX() + 0.7f, at.getY(),
                at.getZ() - 0.3f));
        SolveResult result = biped.solve();
        assertEquals(IkSolver.Status.SOLVED, result.status());
        assertEquals(feet[0], footAt(biped.getEndEffector("left_foot"))[1], 1e-4);
        assertEquals(feet[1], footAt(biped.getEndEffector("right_foot"))[1], 1e-4);
        double[] centre = centreByHand(biped.getJointValues());
        assertTrue(outside(corners, centre[0], centre[1]) <= 2e-6, "balanced: " + centre[0]);
    }

    private double[] footAt(Bone foot) {
        Point3Df p = biped.getEndEffectorPos(foot);
        return new double[] {p.getX(), p.getY(), p.getZ()};
    }

    @Test
    void aGoalOnTheCentreSaysWhatItIs() {
        CenterOfMassGoal point = CenterOfMassGoal.at(1, 2, 3).withTolerance(1e-3).withWeight(2).withPriority(1);
        assertArrayEquals(new double[] {1, 2, 3}, point.getTarget(), 0);
        assertFalse(point.isOnGround() || point.isBalance());
        assertEquals(0, point.getSupportPolygon().length);
        assertEquals(1e-3, point.getTolerance());
        assertEquals(2, point.getWeight());
        assertEquals(1, point.getPriority());
        assertTrue(CenterOfMassGoal.over(1, 2).isOnGround());
        assertFalse(CenterOfMassGoal.over(1, 2).isBalance());
        CenterOfMassGoal balance = CenterOfMassGoal.inside(0, 0, 2, 0, 1, 1, 2, 2, 0, 2);
        assertTrue(balance.isBalance() && balance.isOnGround());
        // The hull, counter-clockwise: the inner point (1, 1) left out.
        assertArrayEquals(new double[] {0, 0, 2, 0, 2, 2, 0, 2}, balance.getSupportPolygon(), 0);
        assertEquals(0.5, balance.distanceInside(1, 0.5), 1e-15);
        assertEquals(-1, balance.distanceInside(3, 1), 1e-15);
    }

    @Test
    void badGoalsOnTheCentreAreRefusedNamingWhat() throws Exception {
        assertThrows(IllegalArgumentException.class, () -> solver.setCenterOfMassGoal(null));
        IllegalArgumentException odd = assertThrows(IllegalArgumentException.class,
                () -> CenterOfMassGoal.inside(1, 2, 3));
        assertTrue(odd.getMessage().contains("groundPoints"), odd.getMessage());
        assertThrows(IllegalArgumentException.class, () -> CenterOfMassGoal.inside());
        IllegalArgumentException nan = assertThrows(IllegalArgumentException.class,
                () -> CenterOfMassGoal.inside(0, 0, Double.NaN, 1));
        assertTrue(nan.getMessage().contains("groundPoints[2]"), nan.getMessage());
        assertThrows(IllegalArgumentException.class, () -> CenterOfMassGoal.at(0, Double.POSITIVE_INFINITY, 0));
        assertThrows(IllegalArgumentException.class, () -> CenterOfMassGoal.over(1e300, 0));
        // Hostile but allowed: a polygon and a point at the float range's edge leave every answer finite.
        double huge = Float.MAX_VALUE;
        for (CenterOfMassGoal far : new CenterOfMassGoal[] {CenterOfMassGoal.inside(huge, huge, huge, -huge, huge, 0),
            CenterOfMassGoal.at(-huge, huge, huge)}) {
            solver.setCenterOfMassGoal(far);
            double[] out = new double[start.length];
            solver.solve(start, feetHeld(), out);
            for (double value : out) {
                assertTrue(Double.isFinite(value), far + ": " + java.util.Arrays.toString(out));
            }
            assertTrue(Double.isFinite(solver.getPositionError()));
        }
        assertThrows(IllegalArgumentException.class, () -> CenterOfMassGoal.over(0, 0).withTolerance(0));
        IkSolver massless = Robots.ur5().newSolver();
        IllegalStateException none = assertThrows(IllegalStateException.class,
                () -> massless.setCenterOfMassGoal(CenterOfMassGoal.over(0, 0)));
        assertTrue(none.getMessage().contains("mass"), none.getMessage());
        assertFalse(massless.getCenterOfMassGoal().isPresent());
    }
}
