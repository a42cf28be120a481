"""tools/profile_compile.py's table of a loop's final module: numba's mangled names read
back as dotted names, and each function put in its part."""
from test_tools_bad_input import tool

pc = tool("profile_compile")
LOOP = "mbs_loop_f5873493f4d7b640"


def test_mangled_names_read_back():
    assert pc._qualified("_ZN3mbs4loop20_solve_accelerationsB3v51B38c8tJTIeFIjxE5ArrayIdLi1E") == \
        "mbs.loop._solve_accelerations"
    assert pc._qualified("_ZN10controller7hg_main4stepB3v28B84c8tJTIeFIjx") == "controller.hg_main.step"
    # a name that is not numba's (a generated kernel) is kept as it is
    assert pc._qualified("mbs_coman_mass_matrix_bb99646bca49de37") == "mbs_coman_mass_matrix_bb99646bca49de37"


def test_each_function_goes_to_its_part():
    cases = {
        f"_ZN25{LOOP}10_run_stepsB3v94B40c8tJTIeFIjx": "the loop",
        f"_ZN7cpython25{LOOP}10_run_stepsB3v94B40c8t": "CPython wrapper",
        "_ZN31mbs_loop_model_22fd4f30be67d61b12_close_loopsB3v34B50": "the model's loop pieces",
        "_ZN3mbs4loop8_combineB3v49B38c8tJTIeFIjxB2": "generic pieces",
        "_ZN3mbs6linalg9lu_factorB3v47B38c8tJTIeFIjx": "generic pieces",
        "mbs_coman_groundwalker_tree_solve_870c8322256994e2": "generated kernels",
        "_ZN11coman_model6ground10ext_forcesB3v42B38c8": "hooks: coman_model",
        "_ZN10controller7hg_main4stepB3v28B84c8tJTIeFIjx": "hooks: controller",
    }
    for symbol, part in cases.items():
        assert pc.module_origin(symbol, LOOP).startswith(part), symbol
    # another loop's functions are not this loop's
    assert not pc.module_origin("_ZN25mbs_loop_0123456789abcdef10_run_stepsB3", LOOP).startswith("the loop")
