"""The project's build tools, run from the repository root as ``python -m tools.NAME``.

``editions`` (the notebook editions), ``student_site``, ``kit`` (the student kit), ``course``,
``course_setup``, ``answers``, ``pdf``, ``execute`` (each chapter executed once), ``serve`` (a
local HTTP server for tests and the PDF editions), ``bookconfig``, ``myst2md``, ``lms_grades``.
``kernel_launch.py`` and ``prp3_grading.py`` are copied out of the package (into a course's
kernelspec and directory) and import nothing from it.
"""
