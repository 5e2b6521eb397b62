"""SciPy peer implementation of trackride's ride model (MODEL.md sections 2-4).

An independent implementation for benchmarking: the same equations written with numpy,
integrated by scipy.integrate.solve_ivp. See bench/peer/README.md for the case schema.
"""
