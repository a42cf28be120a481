; ModuleID = "mbs_coman_skywalker_ropes_joint_trig_f53832ad2fe9881e"
target triple = "unknown-unknown-unknown"
target datalayout = ""

define void @"mbs_coman_skywalker_ropes_joint_trig_f53832ad2fe9881e"(double* noalias %"q", double* noalias %"trig") noinline nounwind
{
entry:
  %".4" = getelementptr inbounds double, double* %"q", i64 3
  %".5" = load double, double* %".4"
  %"S_FB_R1" = call double @"llvm.sin.f64"(double %".5")
  %".7" = getelementptr inbounds double, double* %"q", i64 3
  %".8" = load double, double* %".7"
  %"C_FB_R1" = call double @"llvm.cos.f64"(double %".8")
  %".10" = getelementptr inbounds double, double* %"q", i64 4
  %".11" = load double, double* %".10"
  %"S_FB_R2" = call double @"llvm.sin.f64"(double %".11")
  %".13" = getelementptr inbounds double, double* %"q", i64 4
  %".14" = load double, double* %".13"
  %"C_FB_R2" = call double @"llvm.cos.f64"(double %".14")
  %".16" = getelementptr inbounds double, double* %"q", i64 5
  %".17" = load double, double* %".16"
  %"S_FB_R3" = call double @"llvm.sin.f64"(double %".17")
  %".19" = getelementptr inbounds double, double* %"q", i64 5
  %".20" = load double, double* %".19"
  %"C_FB_R3" = call double @"llvm.cos.f64"(double %".20")
  %".22" = getelementptr inbounds double, double* %"q", i64 6
  %".23" = load double, double* %".22"
  %"S_RHipSag" = call double @"llvm.sin.f64"(double %".23")
  %".25" = getelementptr inbounds double, double* %"q", i64 6
  %".26" = load double, double* %".25"
  %"C_RHipSag" = call double @"llvm.cos.f64"(double %".26")
  %".28" = getelementptr inbounds double, double* %"q", i64 7
  %".29" = load double, double* %".28"
  %"S_RKneeSag" = call double @"llvm.sin.f64"(double %".29")
  %".31" = getelementptr inbounds double, double* %"q", i64 7
  %".32" = load double, double* %".31"
  %"C_RKneeSag" = call double @"llvm.cos.f64"(double %".32")
  %".34" = getelementptr inbounds double, double* %"q", i64 8
  %".35" = load double, double* %".34"
  %"S_RAnkSag" = call double @"llvm.sin.f64"(double %".35")
  %".37" = getelementptr inbounds double, double* %"q", i64 8
  %".38" = load double, double* %".37"
  %"C_RAnkSag" = call double @"llvm.cos.f64"(double %".38")
  %".40" = getelementptr inbounds double, double* %"q", i64 9
  %".41" = load double, double* %".40"
  %"S_LHipSag" = call double @"llvm.sin.f64"(double %".41")
  %".43" = getelementptr inbounds double, double* %"q", i64 9
  %".44" = load double, double* %".43"
  %"C_LHipSag" = call double @"llvm.cos.f64"(double %".44")
  %".46" = getelementptr inbounds double, double* %"q", i64 10
  %".47" = load double, double* %".46"
  %"S_LKneeSag" = call double @"llvm.sin.f64"(double %".47")
  %".49" = getelementptr inbounds double, double* %"q", i64 10
  %".50" = load double, double* %".49"
  %"C_LKneeSag" = call double @"llvm.cos.f64"(double %".50")
  %".52" = getelementptr inbounds double, double* %"q", i64 11
  %".53" = load double, double* %".52"
  %"S_LAnkSag" = call double @"llvm.sin.f64"(double %".53")
  %".55" = getelementptr inbounds double, double* %"q", i64 11
  %".56" = load double, double* %".55"
  %"C_LAnkSag" = call double @"llvm.cos.f64"(double %".56")
  %".58" = getelementptr inbounds double, double* %"trig", i64 3
  store double %"S_FB_R1", double* %".58"
  %".60" = getelementptr inbounds double, double* %"trig", i64 15
  store double %"C_FB_R1", double* %".60"
  %".62" = getelementptr inbounds double, double* %"trig", i64 4
  store double %"S_FB_R2", double* %".62"
  %".64" = getelementptr inbounds double, double* %"trig", i64 16
  store double %"C_FB_R2", double* %".64"
  %".66" = getelementptr inbounds double, double* %"trig", i64 5
  store double %"S_FB_R3", double* %".66"
  %".68" = getelementptr inbounds double, double* %"trig", i64 17
  store double %"C_FB_R3", double* %".68"
  %".70" = getelementptr inbounds double, double* %"trig", i64 6
  store double %"S_RHipSag", double* %".70"
  %".72" = getelementptr inbounds double, double* %"trig", i64 18
  store double %"C_RHipSag", double* %".72"
  %".74" = getelementptr inbounds double, double* %"trig", i64 7
  store double %"S_RKneeSag", double* %".74"
  %".76" = getelementptr inbounds double, double* %"trig", i64 19
  store double %"C_RKneeSag", double* %".76"
  %".78" = getelementptr inbounds double, double* %"trig", i64 8
  store double %"S_RAnkSag", double* %".78"
  %".80" = getelementptr inbounds double, double* %"trig", i64 20
  store double %"C_RAnkSag", double* %".80"
  %".82" = getelementptr inbounds double, double* %"trig", i64 9
  store double %"S_LHipSag", double* %".82"
  %".84" = getelementptr inbounds double, double* %"trig", i64 21
  store double %"C_LHipSag", double* %".84"
  %".86" = getelementptr inbounds double, double* %"trig", i64 10
  store double %"S_LKneeSag", double* %".86"
  %".88" = getelementptr inbounds double, double* %"trig", i64 22
  store double %"C_LKneeSag", double* %".88"
  %".90" = getelementptr inbounds double, double* %"trig", i64 11
  store double %"S_LAnkSag", double* %".90"
  %".92" = getelementptr inbounds double, double* %"trig", i64 23
  store double %"C_LAnkSag", double* %".92"
  ret void
}

declare double @"llvm.sin.f64"(double %".1")

declare double @"llvm.cos.f64"(double %".1")
