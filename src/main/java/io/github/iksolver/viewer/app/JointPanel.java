package io.github.iksolver.viewer.app;

import io.github.iksolver.ik.Bone;
import io.github.iksolver.ik.JointSystem;

import java.awt.Font;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import javax.swing.BoxLayout;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JSlider;

/**
 * One slider per joint, over its limits (±180° for a joint without), its value in degrees or
 * metres beside its name. Dragging a slider sets that joint (forward kinematics) and holds the
 * targets where the effectors then are; the sliders follow the robot as it moves.
 */
public final class JointPanel extends JPanel {
    private static final long serialVersionUID = 1L;
    /** Slider positions over a joint's range. */
    static final int STEPS = 2000;

    private final transient RobotScene scene;
    private final List<JSlider> sliders = new ArrayList<>();
    private final List<JLabel> labels = new ArrayList<>();
    private final double[] low;
    private final double[] high;
    /** Set while the sliders are moved to follow the robot, so that the moves are not taken for the user's. */
    private boolean following;

    JointPanel(RobotScene scene) {
        this.scene = scene;
        JointSystem system = scene.system();
        int n = system.getNumJoints();
        low = new double[n];
        high = new double[n];
        setLayout(new BoxLayout(this, BoxLayout.Y_AXIS));
        Font mono = new Font(Font.MONOSPACED, Font.PLAIN, 11);
        for (int i = 0; i < n; i++) {
            low[i] = Double.isFinite(system.getMinValue(i)) ? system.getMinValue(i) : -Math.PI;
            high[i] = Double.isFinite(system.getMaxValue(i)) ? system.getMaxValue(i) : Math.PI;
            JLabel label = new JLabel();
            label.setFont(mono);
            JSlider slider = new JSlider(0, STEPS, 0);
            int joint = i;
            slider.addChangeListener(e -> {
                if (!following) {
                    moved(joint);
                }
            });
            labels.add(label);
            sliders.add(slider);
            add(label);
            add(slider);
        }
        refresh();
    }

    List<JSlider> sliders() {
        return sliders;
    }

    /** The value of slider position {@code position} of joint {@code i}. */
    double valueAt(int i, int position) {
        return low[i] + (high[i] - low[i]) * position / STEPS;
    }

    private void moved(int i) {
        double[] values = scene.system().getJointValues();
        values[i] = valueAt(i, sliders.get(i).getValue());
        scene.setJointValues(values);
        refresh();
    }

    /** Moves the sliders and labels to the robot's joint values. */
    void refresh() {
        JointSystem system = scene.system();
        double[] values = system.getJointValues();
        following = true;
        try {
            for (int i = 0; i < values.length; i++) {
                double span = high[i] - low[i];
                int position = span > 0 ? (int) Math.round((values[i] - low[i]) / span * STEPS) : 0;
                if (sliders.get(i).getValue() != position && !sliders.get(i).getValueIsAdjusting()) {
                    sliders.get(i).setValue(Math.max(0, Math.min(STEPS, position)));
                }
                labels.get(i).setText(label(system.get(i), values[i], low[i], high[i]));
            }
        } finally {
            following = false;
        }
    }

    private static String label(Bone bone, double value, double low, double high) {
        if (bone.isPrismatic()) {
            return String.format(Locale.ROOT, "%-18s %8.4f m  [%.3f, %.3f]", bone.getName(), value, low, high);
        }
        return String.format(Locale.ROOT, "%-18s %7.1f°  [%.0f, %.0f]", bone.getName(), Math.toDegrees(value),
                Math.toDegrees(low), Math.toDegrees(high));
    }
}
