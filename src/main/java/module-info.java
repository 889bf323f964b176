/**
 * iksolver: inverse kinematics for Java, and a small software-rasterised viewer.
 *
 * <p>The API is three packages: {@link io.github.iksolver.math} (vectors, quaternions,
 * matrices, transforms), {@link io.github.iksolver.ik} (the manual's {@code Bone} and
 * {@code JointSystem}, URDF robots, goals and the {@code IkSolver} engine API) and
 * {@link io.github.iksolver.viewer} (camera, meshes, rasteriser). Every other package is the
 * engine, the viewer's applications or the command line: not exported, free to change.
 *
 * <p>The jar also works on the class path, where nothing is hidden but only those three packages
 * are the API.
 */
module io.github.iksolver {
    requires java.desktop;

    exports io.github.iksolver.math;
    exports io.github.iksolver.ik;
    exports io.github.iksolver.viewer;
}
