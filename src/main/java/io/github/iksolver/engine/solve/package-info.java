/**
 * Whole solves and the main loop: the restarting Levenberg-Marquardt solver with its posture
 * polish and goals solved component by component ({@code RestartingSolver}), a method's own
 * passes iterated ({@code MethodSolver}), batches on several threads ({@code BatchSolver}), the
 * main loop's frames and its plans spread over frames ({@code GoalFollower}), one move rule a
 * kind of frame ({@code MoveRule}: Jacobian, FABRIK, CCD), and the one settings object with its
 * one set of defaults ({@code SolverSettings}).
 *
 * <h2>Conventions</h2>
 * Every solve is bounded by work (steps), never by the clock unless a time budget is given, and
 * reseeds its generator, so that an answer depends only on its inputs. May use every engine
 * package but {@code urdf}, {@code math} and the JDK.
 */
package io.github.iksolver.engine.solve;
