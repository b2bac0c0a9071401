"""Fixed-function OpenGL throughput: shadelab.gl against PyOpenGL on Mesa (llvmpipe), one run.

The same lit UV sphere is drawn into a 256 x 256 RGBA8 + depth framebuffer (--size), with
glFinish (and on shadelab the read-back) included in every time:

* immediate mode, one glBegin(GL_TRIANGLES) with glNormal3f + glVertex3f per vertex, and the
  lecture's style, a glBegin/glEnd per triangle: vertices (glNormal3f + glVertex3f pairs) per
  second;
* vertex arrays, glVertexPointer + glNormalPointer + glDrawElements of a finer sphere:
  triangles per second, beside the stages the GL path drives, timed alone on the same data:
  the rasterizer's vertex stage (transform and lighting, shadelab.raster.vertex) and
  shadelab.raster.draw_triangles: the rasterizer's own speed.

Each is timed after a warm-up run (Numba compiles on first use), best of seven; shadelab is
timed before Mesa is loaded into the process.

    .venv/bin/python benchmarks/gl_vs_pyopengl.py
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path
from typing import Callable

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
from tests.reference.oracles import mesa_available, mesa_render  # noqa: E402

from shadelab import gl, lighting, raster, transform  # noqa: E402
from shadelab.raster.vertex import light_vertices, to_eye  # noqa: E402
from shadelab.scratch import Scratch  # noqa: E402
from shadelab.scene.primitives import uvsphere  # noqa: E402

def best_of(run: Callable[[], None], repeats: int = 7) -> float:
    """Best wall time of `repeats` runs after one warm-up."""
    run()
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        run()
        times.append(time.perf_counter() - start)
    return min(times)


def setup(GL, size: int) -> None:
    """Viewport, projection, light and material, the same on both."""
    GL.glViewport(0, 0, size, size)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(-1.2, 1.2, -1.2, 1.2, -2.0, 2.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (1.0, 1.0, 2.0, 0.0))
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_SPECULAR, (0.5, 0.5, 0.5, 1.0))
    GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 30.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)


def immediate(GL, corners: list, per_triangle: bool) -> None:
    """glNormal3f + glVertex3f for every corner (unit sphere: the normal is the position)."""
    glBegin, glEnd, glNormal3f, glVertex3f = GL.glBegin, GL.glEnd, GL.glNormal3f, GL.glVertex3f
    if per_triangle:
        for k in range(0, len(corners), 3):
            glBegin(GL.GL_TRIANGLES)
            for x, y, z in corners[k:k + 3]:
                glNormal3f(x, y, z)
                glVertex3f(x, y, z)
            glEnd()
    else:
        glBegin(GL.GL_TRIANGLES)
        for x, y, z in corners:
            glNormal3f(x, y, z)
            glVertex3f(x, y, z)
        glEnd()
    GL.glFinish()


def arrays(GL, vertices: np.ndarray, triangles: np.ndarray) -> None:
    """The mesh through client arrays and one glDrawElements."""
    GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
    GL.glEnableClientState(GL.GL_NORMAL_ARRAY)
    GL.glVertexPointer(3, GL.GL_FLOAT, 0, vertices)
    GL.glNormalPointer(GL.GL_FLOAT, 0, vertices)
    GL.glDrawElements(GL.GL_TRIANGLES, triangles.size, GL.GL_UNSIGNED_INT, triangles)
    GL.glDisableClientState(GL.GL_NORMAL_ARRAY)
    GL.glDisableClientState(GL.GL_VERTEX_ARRAY)
    GL.glFinish()


def on_mesa(draw: Callable[[], None], size: int) -> float:
    """Time of `draw` in an OSMesa context (set up the same way)."""
    from OpenGL import GL

    timing: list[float] = []
    mesa_render(size, size, lambda: (setup(GL, size), timing.append(best_of(draw))))
    return timing[0]


def on_shadelab(draw: Callable[[], None], size: int) -> float:
    """Time of `draw` plus the read-back, in a shadelab context."""
    ctx = gl.Context(size, size)
    setup(gl, size)
    seconds = best_of(lambda: (draw(), ctx.rgba8()))
    ctx.release()
    return seconds


def stages_alone(vertices: np.ndarray, triangles: np.ndarray, size: int) -> tuple[float, float]:
    """Times of the rasterizer's own stages called directly on the same mesh, light, material
    and buffers as the GL path: the vertex stage (shadelab.raster.vertex's to_eye and
    light_vertices) and shadelab.raster.draw_triangles."""
    positions = vertices.astype(np.float64)
    modelview, projection = transform.identity(), transform.ortho(-1.2, 1.2, -1.2, 1.2, -2, 2)
    lights = np.zeros((1, lighting.LIGHT_FIELDS))
    lights[0, :4] = (1.0, 1.0, 2.0, 0.0)
    lights[0, lighting.L_SPOT_CUTOFF], lights[0, lighting.L_SPOT_COS_CUTOFF] = 180.0, -1.0
    lights[0, lighting.L_DIFFUSE:lighting.L_SPECULAR + 3] = 1.0
    lights[0, lighting.L_ATTENUATION] = 1.0
    material = np.zeros((2, lighting.MATERIAL_FIELDS))
    material[:, :3], material[:, 3:6], material[:, 6:9], material[:, 12] = 0.2, 0.8, 0.5, 30.0
    fb = raster.Framebuffer(size, size)
    scratch = Scratch()

    def vertex_stage() -> tuple[np.ndarray, np.ndarray]:
        eye, normals, clip = to_eye(positions, positions, modelview, projection, unit=False,
                                    scratch=scratch)
        colors, _ = light_vertices(eye, normals, 0, lighting.INFINITE_VIEWER_EYE, lights,
                                   material, np.full(3, 0.2), "blinn", False, False,
                                   scratch=scratch)
        return clip, colors

    shading = best_of(vertex_stage)
    clip, colors = vertex_stage()
    state = raster.RasterState()
    drawing = best_of(lambda: (fb.clear((0, 0, 0, 0), 1.0),
                               raster.draw_triangles(fb, state, clip, colors, None, triangles)))
    return shading, drawing


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--immediate", type=int, nargs=2, default=(64, 32),
                        help="UV sphere (slices, stacks) for immediate mode")
    parser.add_argument("--arrays", type=int, nargs=2, default=(400, 200),
                        help="UV sphere (slices, stacks) for vertex arrays")
    parser.add_argument("--size", type=int, default=256, help="framebuffer width = height")
    args = parser.parse_args()

    small = uvsphere(*args.immediate)
    corners = small.vertices[small.triangles].reshape(-1, 3).tolist()
    big = uvsphere(*args.arrays)
    vertices = big.vertices.astype(np.float32)
    triangles = big.triangles.astype(np.uint32)
    # shadelab first, before Mesa is loaded: once llvmpipe has run in the process, Numba's
    # parallel kernels run markedly slower (measured: 20 ms -> 37 ms for the arrays case)
    modes = (("one glBegin", False), ("glBegin per triangle", True))
    ours = [on_shadelab(lambda: immediate(gl, corners, per), args.size) for _, per in modes]
    ours_arrays = on_shadelab(lambda: arrays(gl, vertices, triangles), args.size)
    shading, drawing = stages_alone(big.vertices, big.triangles, args.size)
    problem = mesa_available()
    if problem:
        sys.exit(f"Mesa is not available: {problem}")
    from OpenGL import GL as mesa_gl

    mesa = [on_mesa(lambda: immediate(mesa_gl, corners, per), args.size) for _, per in modes]
    mesa_arrays = on_mesa(lambda: arrays(mesa_gl, vertices, triangles), args.size)

    print(f"immediate mode: {len(corners)} vertices ({len(corners) // 3} triangles), "
          f"{args.size}x{args.size}")
    for (label, _), theirs, mine in zip(modes, mesa, ours):
        print(f"  {label:22s} PyOpenGL+Mesa {len(corners) / theirs / 1e3:8.1f} k vertices/s   "
              f"shadelab {len(corners) / mine / 1e3:8.1f} k vertices/s   "
              f"shadelab / Mesa = {theirs / mine:5.2f}")
    rate = lambda seconds: len(triangles) / seconds / 1e6  # noqa: E731
    print(f"vertex arrays: {len(vertices)} vertices, {len(triangles)} triangles, "
          f"{args.size}x{args.size}")
    print(f"  glDrawElements         PyOpenGL+Mesa {rate(mesa_arrays):8.2f} M triangles/s   "
          f"shadelab {rate(ours_arrays):8.2f} M triangles/s   "
          f"shadelab / Mesa = {mesa_arrays / ours_arrays:5.2f}")
    print(f"  the stages alone: vertex stage {shading * 1e3:.1f} ms + raster.draw_triangles "
          f"{drawing * 1e3:.1f} ms = {(shading + drawing) * 1e3:.1f} ms "
          f"({rate(shading + drawing):.2f} M triangles/s); the GL path {ours_arrays * 1e3:.1f} ms "
          f"= {ours_arrays / (drawing + shading):4.2f} x the stages' time")

if __name__ == "__main__":
    main()
