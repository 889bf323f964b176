package io.github.iksolver.ik;

import io.github.iksolver.testing.UrdfText;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.nio.file.Path;
import java.util.List;

import static io.github.iksolver.testing.UrdfText.axis;
import static io.github.iksolver.testing.UrdfText.joint;
import static io.github.iksolver.testing.UrdfText.limit;
import static io.github.iksolver.testing.UrdfText.links;
import static io.github.iksolver.testing.UrdfText.origin;
import static org.junit.jupiter.api.Assertions.assertEquals;

/**
 * The tips a whole robot gets when none are named ({@code JointSystem.fromUrdf(file)}): the ends
 * of its limbs, not its gripper's fingers, sensors or wheels.
 */
class DefaultTipsTest {
    @TempDir
    Path folder;

    private static String revolute(String name, String parent, String child, double z) {
        return joint(name, "revolute", parent, child, origin(0, 0, z) + axis(0, 1, 0) + limit(-2, 2));
    }

    private static String fixed(String name, String parent, String child, double z) {
        return joint(name, "fixed", parent, child, origin(0, 0, z));
    }

    /** Two revolute joints up from the base to a hand, and {@code onHand} below it. */
    private List<String> tips(String name, String onHand) throws Exception {
        String body = links("base", "link1", "link2", "hand") + revolute("j1", "base", "link1", 0.3)
                + revolute("j2", "link1", "link2", 0.4) + fixed("wrist", "link2", "hand", 0.1) + onHand;
        return JointSystem.fromUrdf(UrdfText.write(folder, name + ".urdf", body)).getEndEffectorNames();
    }

    private static String finger(String name, String mimic) {
        return joint(name, "prismatic", "hand", name + "_link", origin(0, 0, 0.05) + axis(0, 1, 0) + limit(0, 0.04)
                + mimic) + links(name + "_link");
    }

    @Test
    void aParallelGripperIsSolvedAtItsToolFrameNotAtItsFingers() throws Exception {
        String gripper = finger("finger1", "") + finger("finger2", "<mimic joint=\"finger1\"/>") + links("hand_tcp")
                + fixed("tcp", "hand", "hand_tcp", 0.1) + links("camera_link") + fixed("camera", "hand", "camera_link",
                0.02);
        assertEquals(List.of("hand_tcp"), tips("panda-like", gripper));
    }

    @Test
    void aGripperWithoutAToolFrameIsSolvedAtItsHand() throws Exception {
        assertEquals(List.of("hand"), tips("plain", finger("finger1", "") + finger("finger2", "")));
    }

    @Test
    void theFingersOfAHandWhoseFingersTurnAreItsTips() throws Exception {
        String fingers = links("index1", "index_tip", "thumb1", "thumb_tip")
                + revolute("index_base", "hand", "index1", 0.05) + revolute("index_end", "index1", "index_tip", 0.03)
                + revolute("thumb_base", "hand", "thumb1", 0.05) + revolute("thumb_end", "thumb1", "thumb_tip", 0.03);
        assertEquals(List.of("index_tip", "thumb_tip"), tips("hand", fingers));
    }

    @Test
    void sensorsOnMovingLinksAndWheelsAreNotTips() throws Exception {
        String body = links("base", "link1", "tool0", "head", "head_camera", "imu_link", "wheel_left", "wheel_right")
                + revolute("j1", "base", "link1", 0.3) + fixed("flange", "link1", "tool0", 0.2)
                + revolute("pan", "base", "head", 0.5) + fixed("camera", "head", "head_camera", 0.05)
                + revolute("tilt", "head", "imu_link", 0.05)
                + joint("left", "continuous", "base", "wheel_left", origin(0, 0.2, 0) + axis(0, 1, 0))
                + joint("right", "continuous", "base", "wheel_right", origin(0, -0.2, 0) + axis(0, 1, 0));
        // The head's camera and IMU are sensors, so the head's branch ends in no tip; the wheels carry the robot.
        assertEquals(List.of("tool0"),
                JointSystem.fromUrdf(UrdfText.write(folder, "mobile.urdf", body)).getEndEffectorNames());
    }

    @Test
    void aGantryOfPrismaticJointsKeepsItsTip() throws Exception {
        String body = links("base", "x", "y", "z")
                + joint("jx", "prismatic", "base", "x", origin(0, 0, 0.5) + axis(1, 0, 0) + limit(0, 1))
                + joint("jy", "prismatic", "x", "y", origin(0, 0, 0) + axis(0, 1, 0) + limit(0, 1))
                + joint("jz", "prismatic", "y", "z", origin(0, 0, 0) + axis(0, 0, 1) + limit(-0.3, 0));
        assertEquals(List.of("z"), JointSystem.fromUrdf(UrdfText.write(folder, "gantry.urdf", body))
                .getEndEffectorNames());
    }

    @Test
    void aToolFrameIsPreferredToAnIndicatorsFrameOnTheSameHand() throws Exception {
        String onHand = links("gripper_led_frame", "gripper_tool_frame") + fixed("led", "hand", "gripper_led_frame",
                0.01)
                + fixed("tool", "hand", "gripper_tool_frame", 0.1);
        assertEquals(List.of("gripper_tool_frame"), tips("indicator", onHand));
    }

    @Test
    void sensorWordsAreFoundInCamelCaseAndARobotOfSensorsAloneKeepsThem() throws Exception {
        String body = links("base", "TorsoIMULink", "headCamera", "armEnd")
                + revolute("torso", "base", "TorsoIMULink", 0.3) + revolute("neck", "base", "headCamera", 0.5)
                + revolute("shoulder", "base", "armEnd", 0.2);
        assertEquals(List.of("armEnd"), JointSystem.fromUrdf(UrdfText.write(folder, "camel.urdf", body))
                .getEndEffectorNames());
        String onlyCamera = links("base", "camera_link") + revolute("pan", "base", "camera_link", 0.3);
        assertEquals(List.of("camera_link"), JointSystem.fromUrdf(UrdfText.write(folder, "camera.urdf", onlyCamera))
                .getEndEffectorNames(), "better the leaves than no tip at all");
    }

    @Test
    void aLinkFixedBesideAJointThatGoesOnIsNoTipButAWheeledLegsContactIs() throws Exception {
        // A quadruped's leg as published: a collision-only shoulder link fixed to the hip beside the thigh joint,
        // and the foot at the end; a wheeled leg's contact frame fixed beside its wheel's joint.
        String body = links("body", "hip", "shoulder", "thigh", "foot", "ankle", "contact", "wheel")
                + revolute("hip_joint", "body", "hip", 0) + fixed("shoulder_fixed", "hip", "shoulder", 0.05)
                + revolute("thigh_joint", "hip", "thigh", 0.08) + fixed("foot_fixed", "thigh", "foot", -0.2)
                + revolute("ankle_joint", "body", "ankle", -0.3) + fixed("contact_fixed", "ankle", "contact", -0.1)
                + joint("wheel_joint", "continuous", "ankle", "wheel", origin(0, 0, -0.1) + axis(0, 1, 0));
        assertEquals(List.of("foot", "contact"),
                JointSystem.fromUrdf(UrdfText.write(folder, "legs.urdf", body)).getEndEffectorNames());
    }
}
