@njit(cache=True, inline="always", _nrt=False)
def _close_loops(w):
    """Newton-Raphson on h(q) = 0 for q_v, then qd_v from J qd = 0. Returns iterations
    (negative if it did not converge)."""
    nv = w.iv.shape[0]
    if nv == 0:
        return 0
    for it in range(NR_MAX_ITER):
        constraints(w.q, w.qd, w.params, w.h, w.Jh, w.jdqd)
        err = 0.0
        for k in range(nv):
            err = max(err, abs(w.h[k]))
        for a in range(nv):
            for b in range(nv):
                w.Jv[a, b] = w.Jh[a, w.iv[b]]
        if err < w.tol[0]:
            break
        if not lu_factor(w.Jv, nv, w.piv):
            return -1 - it
        for k in range(nv):
            w.tmp[k] = -w.h[k]
        lu_solve(w.Jv, nv, w.piv, w.tmp)
        for k in range(nv):
            w.q[w.iv[k]] += w.tmp[k]
    else:
        return -NR_MAX_ITER
    # velocities: Jv qd_v = -(Ju qd_u + Jc qd_c)
    lu_factor(w.Jv, nv, w.piv)
    for a in range(nv):
        w.qd[w.iv[a]] = 0.0
    for a in range(nv):
        s = 0.0
        for j in range(w.q.shape[0]):
            s += w.Jh[a, j] * w.qd[j]
        w.tmp[a] = -s
    lu_solve(w.Jv, nv, w.piv, w.tmp)
    for a in range(nv):
        w.qd[w.iv[a]] = w.tmp[a]
    constraints(w.q, w.qd, w.params, w.h, w.Jh, w.jdqd)  # jdqd at the closed state
    return it


@njit(cache=True, inline="always", _nrt=False)
def _point_kinematics(w):
    if w.flags[F_KIN]:
        point_kinematics(w.q, w.qd, w.params, w.P, w.R, w.V, w.OM)


@njit(cache=True, inline="always", _nrt=False)
def _link_kinematics(w):
    if w.flags[F_LINK]:
        link_kinematics(w.q, w.qd, w.params, w.Z, w.Zd, w.JZ)


@njit(cache=True, inline="always", _nrt=False)
def _solve_accelerations(w):
    """M, c, then the reduced equations; fills qdd (all) and Qc. False if M singular."""
    n = w.q.shape[0]
    mass_matrix(w.q, w.params, w.M)
    nonlinear_terms(w.q, w.qd, w.frc, w.trq, w.params, w.c)
    nu, nv, nc = w.iu.shape[0], w.iv.shape[0], w.ic.shape[0]
    # r = Qq - c - M e, e = accelerations of c coordinates (and bv for v)
    for i in range(n):
        w.qdd[i] = w.qdd_c[i] if nc > 0 else 0.0
    if nv > 0:  # bv = -Jv^-1 (jdqd + Jc qdd_c); B = -Jv^-1 Ju
        for a in range(nv):
            s = w.jdqd[a]
            for k in range(nc):
                s += w.Jh[a, w.ic[k]] * w.qdd_c[w.ic[k]]
            w.bv[a] = -s
        lu_solve(w.Jv, nv, w.piv, w.bv)
        for a in range(nv):
            w.qdd[w.iv[a]] = w.bv[a]
        for k in range(nu):
            for a in range(nv):
                w.tmp[a] = -w.Jh[a, w.iu[k]]
            lu_solve(w.Jv, nv, w.piv, w.tmp)
            for a in range(nv):
                w.B[a, k] = w.tmp[a]
    for i in range(n):
        s = w.Qq[i] - w.c[i]
        if nc > 0 or nv > 0:  # qdd holds only the imposed (c) and bv (v) parts here
            for j in range(n):
                s -= w.M[i, j] * w.qdd[j]
        w.r[i] = s
    if nv == 0:
        for a in range(nu):
            ia = w.iu[a]
            for b in range(a + 1):
                w.L[a, b] = w.M[ia, w.iu[b]]
            w.tmp[a] = w.r[ia]
        if not ltl_factor(w.L, w.parent_u, nu):
            return False
        ltl_solve(w.L, w.parent_u, nu, w.tmp)
    else:
        # G = M T (n x nu); Mr = G[u] + B^T G[v]; rhs = r[u] + B^T r[v]
        for k in range(nu):
            for i in range(n):
                s = w.M[i, w.iu[k]]
                for a in range(nv):
                    s += w.M[i, w.iv[a]] * w.B[a, k]
                w.G[i, k] = s
        for a in range(nu):
            for b in range(nu):
                s = w.G[w.iu[a], b]
                for v in range(nv):
                    s += w.B[v, a] * w.G[w.iv[v], b]
                w.L[a, b] = s
            s = w.r[w.iu[a]]
            for v in range(nv):
                s += w.B[v, a] * w.r[w.iv[v]]
            w.tmp[a] = s
        if not chol_factor(w.L, nu):
            return False
        chol_solve(w.L, nu, w.tmp)
    for a in range(nu):
        w.qdd[w.iu[a]] = w.tmp[a]
    for a in range(nv):
        s = w.bv[a]
        for k in range(nu):
            s += w.B[a, k] * w.tmp[k]
        w.qdd[w.iv[a]] = s
    if nc == 0:
        return True
    # forces needed at locked/driven joints (constraint reactions removed)
    for i in range(n):
        s = w.c[i] - w.Qq[i]
        for j in range(n):
            s += w.M[i, j] * w.qdd[j]
        w.r[i] = s
    for k in range(nc):
        w.Qc[w.ic[k]] = w.r[w.ic[k]]
    if nv > 0 and nc > 0:  # lambda: Jv^T lam = r[v]; Qc -= Jc^T lam
        for a in range(nv):
            for b in range(nv):
                w.G[a, b] = w.Jh[b, w.iv[a]]
            w.bv[a] = w.r[w.iv[a]]
        lu_factor(w.G, nv, w.piv)
        lu_solve(w.G, nv, w.piv, w.bv)
        for k in range(nc):
            s = 0.0
            for a in range(nv):
                s += w.Jh[a, w.ic[k]] * w.bv[a]
            w.Qc[w.ic[k]] -= s
        # restore the factors of Jv for the next use
        for a in range(nv):
            for b in range(nv):
                w.Jv[a, b] = w.Jh[a, w.iv[b]]
        lu_factor(w.Jv, nv, w.piv)
    return True


@njit(cache=True, inline="always", _nrt=False)
def _evaluate(t, y, ydot, w):
    """ydot = f(t, y); leaves the whole consistent state in w. Returns status (0 ok).

    The NaN guard checks the accelerations (and the reactions at imposed coordinates)
    where they are computed, in every RK4 stage: a non-finite hook output (driven
    motion, point, link or joint forces) always reaches them, and stays in w for
    mbs.dirdyn.fault_detail to name the hook and the entry. One sum per array: see
    mbs.dirdyn._nonfinite_index."""
    _load_state(w, y)
    hook_driven_joints(t, w.user, w.qc, w.qdc, w.qddc)
    _set_driven(w)
    if _close_loops(w) < 0:
        return 2
    _clear_forces(w)
    _point_kinematics(w)
    if w.flags[F_EXT]:
        hook_ext_forces(t, w.P, w.R, w.V, w.OM, w.ux, w.user, w.F)
        _apply_point_forces(w)
    if w.flags[F_LINK]:
        _link_kinematics(w)
        hook_link_forces(t, w.Z, w.Zd, w.ux, w.user, w.Fl)
        _apply_link_forces(w)
    hook_joint_forces(t, w.q, w.qd, w.ux, w.user, w.Qq)
    if not _solve_accelerations(w):
        return 3
    if _check_dynamics(w, t):
        return FAULT_QDD
    hook_derivatives(t, w.q, w.qd, w.ux, w.user, w.uxd)
    if _check_output(w, FAULT_UXD, w.uxd, t):
        return FAULT_UXD
    _store_derivative(w, ydot)
    return 0


@njit(cache=True, inline="always", _nrt=False)
def _post_step(t, y, w):
    """Kinematics at the accepted state (no dynamics), then the discrete hooks."""
    _load_state(w, y)
    hook_driven_joints(t, w.user, w.qc, w.qdc, w.qddc)
    _set_driven(w)
    if _close_loops(w) < 0:
        return 2
    _point_kinematics(w)
    hook_step_update(t, w.q, w.qd, w.P, w.R, w.V, w.OM, w.ux, w.user)
    return 0


@njit(cache=True, inline="always", _nrt=False)
def _record(k, t, w, rec_t, rec_q, rec_qd, rec_qdd, rec_Qq, rec_Qc, rec_ux, rec_ch):
    rec_t[k] = t
    for i in range(w.q.shape[0]):  # element loops: a slice copy may allocate a temporary
        rec_q[k, i] = w.q[i]
        rec_qd[k, i] = w.qd[i]
        rec_qdd[k, i] = w.qdd[i]
        rec_Qq[k, i] = w.Qq[i]
        rec_Qc[k, i] = w.Qc[i]
    for i in range(w.ux.shape[0]):
        rec_ux[k, i] = w.ux[i]
    hook_record(t, w.q, w.qd, w.ux, w.user, rec_ch[k])


@njit(cache=True, _nrt=False)
def _run_steps(t0, dt, step0, n_steps, method, save_every, ctrl_every, y, stage, K,
               w, rec_t, rec_q, rec_qd, rec_qdd, rec_Qq, rec_Qc, rec_ux, rec_ch, counter):
    """Advance n_steps fixed steps from global step index step0 (time t0 + step0 dt).

    K: (4, ny) stage derivatives. One call site of _evaluate (inlined): the stages
    loop over it, which keeps the compiled loop small. counter[0]: records written.
    Returns (status, steps done); status 0 ok, 1 stop hook, 2 loop closure failed,
    3 singular mass matrix, >= 10 non-finite state.
    """
    n_stages = 4 if method == 0 else 1
    for s in range(n_steps):
        step = step0 + s
        t = t0 + step * dt
        for j in range(n_stages):
            tj = _stage_input(j, t, dt, y, K, stage)
            status = _evaluate(tj, stage, K[j], w)
            if j == 0:
                if status == 0:
                    status = _first_nonfinite(w, y, t)
                if status != 0:
                    return status, s
                if step % save_every == 0:
                    _record(counter[0], t, w, rec_t, rec_q, rec_qd, rec_qdd, rec_Qq, rec_Qc, rec_ux,
                            rec_ch)
                    counter[0] += 1
                if hook_stop(t, w.q, w.qd, w.ux, w.user):
                    return 1, s
            elif status != 0:
                return status, s
        _combine(method, y, K, dt)
        t1 = t0 + (step + 1) * dt
        if _post_step(t1, y, w) != 0:
            return 2, s
        if (step + 1) % ctrl_every == 0:
            hook_controller(t1, w.q, w.qd, w.ux, w.user)
    return 0, n_steps
