package io.github.iksolver.ik;

import io.github.iksolver.math.Point3Df;
import io.github.iksolver.math.Quaternion;
import io.github.iksolver.math.Vector3f;
import io.github.iksolver.testing.MainLoopRuns;
import io.github.iksolver.testing.Robots;
import io.github.iksolver.testing.UrdfText;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.file.Path;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** CCD: a pass's turns against hand-computed angles, its limits, and its reach next to DLS's. */
class CoordinateDescentTest {
    @TempDir
    Path folder;

    private static JointSystem ccd(JointSystem system) {
        system.setMethod(SolverMethod.CYCLIC_COORDINATE_DESCENT);
        return system;
    }

    @Test
    void oneJointTurnsExactlyToItsTarget() {
        // A bone of length 2 about +Y: at angle θ its end is (2 cos θ, 0, -2 sin θ).
        Bone root = new Bone(Point3Df.ORIGIN, 2, 0, Vector3f.UNIT_Y);
        root.setAngleConstraint(-90, 90);
        JointSystem arm = ccd(new JointSystem(root));
        double angle = Math.toRadians(5);
        arm.setDesiredEndEffectorPos(Point3Df.of(2 * Math.cos(angle), 0, -2 * Math.sin(angle)));
        arm.moveToTarget();
        assertEquals(5, arm.getJointAngle(0), 1e-4, "the target's angle, in one pass");
        assertEquals(StepStatus.REACHED, arm.moveToTarget());
    }

    @Test
    void anOrientationGoalIsTurnedToExactlyAndAPrismaticJointSlidesByTheError() throws Exception {
        String body = UrdfText.links("base", "turn", "slide")
                + UrdfText.joint("j1", "revolute", "base", "turn", UrdfText.axis(0, 0, 1) + UrdfText.limit(-3, 3))
                + UrdfText.joint("j2", "prismatic", "turn", "slide", UrdfText.origin(0.5, 0, 0) + UrdfText.axis(1, 0, 0)
                + UrdfText.limit(-1, 1));
        Path urdf = UrdfText.write(folder, "turn_slide.urdf", body);
        JointSystem turning = ccd(JointSystem.fromUrdf(urdf, "base", "turn"));
        Quaternion aimed = new Quaternion(Vector3f.UNIT_Z, (float) Math.toRadians(20));
        turning.setDesiredEndEffectorPose(Point3Df.ORIGIN, aimed);
        turning.moveToTarget();
        assertEquals(Math.toRadians(20), turning.getJointValues()[0], 1e-6,
                "the angle between the frames about the axis");

        JointSystem sliding = ccd(JointSystem.fromUrdf(urdf, "base", "slide"));
        sliding.setMaxStepFraction(1);
        sliding.setDesiredEndEffectorPos(new Point3Df(0.8f, 0, 0));
        sliding.moveToTarget();
        assertEquals(0.3, sliding.getJointValues()[1], 1e-6, "0.3 along its axis, with no turn needed");
        assertEquals(0, sliding.getJointValues()[0], 1e-9);
    }

    /**
     * A pan-tilt head whose tip sits on both axes reaches nowhere (reach 0): its goals are aims.
     * Every default scales with the reach, so it once had no step and no weight for orientation,
     * and was UNREACHABLE by every method; now each method, and solve(), aims it.
     */
    @Test
    void aPanTiltHeadThatReachesNowhereStillAims() throws Exception {
        String body = UrdfText.links("base", "pan", "tilt")
                + UrdfText.joint("pan_joint", "revolute", "base", "pan", UrdfText.axis(0, 0, 1) + UrdfText.limit(-3, 3))
                + UrdfText.joint("tilt_joint", "revolute", "pan", "tilt", UrdfText.axis(0, 1, 0) + UrdfText.limit(-1.5,
                        1.5));
        Path urdf = UrdfText.write(folder, "pan_tilt.urdf", body);
        Quaternion aimed = new Quaternion(Vector3f.UNIT_Z, 0.7f).multiply(new Quaternion(Vector3f.UNIT_Y, -0.4f));
        for (SolverMethod method : SolverMethod.values()) {
            JointSystem head = JointSystem.fromUrdf(urdf, "base", "tilt");
            assertEquals(0, head.getMaxReach());
            head.setMethod(method);
            head.setDesiredEndEffectorPose(Point3Df.ORIGIN, aimed);
            StepStatus status = StepStatus.MOVING;
            for (int frame = 0; frame < 2000 && status == StepStatus.MOVING; frame++) {
                status = head.moveToTarget();
            }
            assertEquals(StepStatus.REACHED, status, method + ": " + head.getOrientationError());
            assertEquals(0.7, head.getJointValues()[0], 1e-3, method + " pan");
            assertEquals(-0.4, head.getJointValues()[1], 1e-3, method + " tilt");
        }
        JointSystem head = JointSystem.fromUrdf(urdf, "base", "tilt");
        head.setDesiredEndEffectorPose(Point3Df.ORIGIN, aimed);
        assertTrue(head.solve().converged(), "solve() aims it too");
    }

    @Test
    void theMainLoopReachesWhatDampedLeastSquaresReaches() {
        assertEquals(-1, MainLoopRuns.firstMissedBesideDampedLeastSquares(SolverMethod.CYCLIC_COORDINATE_DESCENT, 2027),
                "every target reached");
    }

    @Test
    void aHingeAtItsLimitNeverFlipsSide() {
        for (SolverMethod method : SolverMethod.values()) {
            Bone root = new Bone(Point3Df.ORIGIN, 2, 0, Vector3f.UNIT_Y);
            Bone forearm = new Bone(root, 1.5, 0, Vector3f.UNIT_Y);
            root.setAngleConstraint(-90, 90);
            forearm.setAngleConstraint(-120, 120);
            JointSystem arm = new JointSystem(root);
            arm.setMethod(method);
            double previous = arm.getJointAngle(0);
            for (int frame = 0; frame < 10_000; frame++) {
                double phase = 2 * Math.PI * frame / 800;
                arm.setDesiredEndEffectorPos(Point3Df.of(3 * Math.cos(phase), 0, -3 * Math.sin(phase)));
                arm.moveToTarget();
                double angle = arm.getJointAngle(0);
                assertTrue(angle >= -90 - 1e-4 && angle <= 90 + 1e-4, method + " frame " + frame + ": " + angle);
                assertTrue(Math.abs(angle - previous) <= 45 + 1e-4, method + " frame " + frame + " jumped from "
                        + previous + " to " + angle);
                previous = angle;
            }
        }
    }

    @Test
    void aHandsFingertipsAreReachedTogether() {
        JointSystem hand = ccd(Robots.hand());
        MainLoopRuns.reachableGoalsForEveryEffector(hand, 8);
        StepStatus status = MainLoopRuns.run(hand);
        assertEquals(StepStatus.REACHED, status);
        for (Bone tip : hand.getEndEffectors()) {
            assertTrue(hand.getError(tip) <= hand.getTolerance(), tip.getName() + " " + hand.getError(tip));
        }
    }

    @Test
    void aUr5PoseIsReached() {
        JointSystem ur5 = ccd(Robots.ur5());
        ur5.setJointValues(new double[] {0.4, -1.1, 1.3, -0.6, 0.9, 0.2});
        Point3Df position = ur5.getEndEffectorPos();
        Quaternion orientation = ur5.getEndEffectorOrientation();
        ur5.setJointValues(new double[6]);
        ur5.setDesiredEndEffectorPose(position, orientation);
        assertEquals(StepStatus.REACHED, MainLoopRuns.run(ur5), ur5.getError() + " left");
    }
}
