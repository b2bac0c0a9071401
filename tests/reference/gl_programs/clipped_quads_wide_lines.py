"""Where Mesa's choices are easy to get wrong: quads split when clipped, wide lines and points at
sub-pixel positions, GL_EQUAL against a cleared depth, and a glFlush in the middle of display.

Covers GL_QUADS with a vertex outside the view volume (and a second glBegin/glEnd of quads that
Mesa merges with it), glLineWidth 2, 3 and 4.5 and glPointSize 2.5, 4 and 7.5 at fractional
window positions (gluOrtho2D), glClearDepth(0.5) with glDepthFunc(GL_EQUAL), glFlush between
draws of a single-buffered window.
"""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

COLOURS = ((1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1))


def quad(corners, z=0.0):
    glBegin(GL_QUADS)
    for colour, (x, y) in zip(COLOURS, corners):
        glColor3fv(colour)
        glVertex3f(x, y, z)
    glEnd()


def display():
    glClearColor(0.1, 0.1, 0.1, 1.0)
    glClearDepth(0.5)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, 160, 0, 120)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    quad([(4, 4), (76, 4), (76, 56), (4, 56)])                 # inside: diagonal 0-2
    quad([(84, 4), (190, 4), (190, 56), (84, 56)])             # clipped: diagonal 1-3
    quad([(4, 64), (50, 64), (50, 116), (4, 116)])             # merged with the next one,
    quad([(60, 64), (100, 64), (100, 140), (60, 116)])         # which is clipped
    glFlush()
    glShadeModel(GL_SMOOTH)
    for width, y in ((2.0, 70.25), (3.0, 80.5), (4.5, 90.75), (2.0, 100.0)):
        glLineWidth(width)
        glBegin(GL_LINES)
        glColor3f(1, 1, 0)
        glVertex2f(108.3, y)
        glColor3f(0, 1, 1)
        glVertex2f(156.6, y + 3.4)
        glEnd()
        glBegin(GL_LINES)
        glVertex2f(105.0 + width * 3 + 0.25, 20.4)
        glVertex2f(105.5 + width * 3 + 0.25, 58.2)
        glEnd()
    glLineWidth(1.0)
    for size, x in ((2.5, 110.25), (4.0, 120.5), (7.5, 135.75)):
        glPointSize(size)
        glBegin(GL_POINTS)
        glColor3f(1, 0.5, 0)
        glVertex2f(x, 112.3)
        glEnd()
    glPointSize(1.0)
    glFlush()
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_EQUAL)   # window z 0.5 = the cleared depth: every fragment passes
    glColor3f(0.6, 0.2, 0.8)
    glBegin(GL_TRIANGLES)
    glVertex3f(62, 8, 0.0)
    glVertex3f(80, 8, 0.0)
    glVertex3f(70, 30, 0.0)
    glEnd()
    glDepthFunc(GL_LESS)
    glDisable(GL_DEPTH_TEST)
    glFlush()


def main():
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(160, 120)
    glutCreateWindow(b"clipped quads and wide lines")
    glutDisplayFunc(display)
    glutMainLoop()


if __name__ == "__main__":
    main()
