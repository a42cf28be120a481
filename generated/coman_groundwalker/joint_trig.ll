; ModuleID = "mbs_coman_groundwalker_joint_trig_1e6b9d1768ce0591"
target triple = "unknown-unknown-unknown"
target datalayout = ""

define void @"mbs_coman_groundwalker_joint_trig_1e6b9d1768ce0591"(double* noalias %"q", double* noalias %"trig") noinline nounwind
{
entry:
  %".4" = getelementptr inbounds double, double* %"q", i64 2
  %".5" = load double, double* %".4"
  %"S_FB_R2" = call double @"llvm.sin.f64"(double %".5")
  %".7" = getelementptr inbounds double, double* %"q", i64 2
  %".8" = load double, double* %".7"
  %"C_FB_R2" = call double @"llvm.cos.f64"(double %".8")
  %".10" = getelementptr inbounds double, double* %"q", i64 3
  %".11" = load double, double* %".10"
  %"S_RHipSag" = call double @"llvm.sin.f64"(double %".11")
  %".13" = getelementptr inbounds double, double* %"q", i64 3
  %".14" = load double, double* %".13"
  %"C_RHipSag" = call double @"llvm.cos.f64"(double %".14")
  %".16" = getelementptr inbounds double, double* %"q", i64 4
  %".17" = load double, double* %".16"
  %"S_RKneeSag" = call double @"llvm.sin.f64"(double %".17")
  %".19" = getelementptr inbounds double, double* %"q", i64 4
  %".20" = load double, double* %".19"
  %"C_RKneeSag" = call double @"llvm.cos.f64"(double %".20")
  %".22" = getelementptr inbounds double, double* %"q", i64 5
  %".23" = load double, double* %".22"
  %"S_RAnkSag" = call double @"llvm.sin.f64"(double %".23")
  %".25" = getelementptr inbounds double, double* %"q", i64 5
  %".26" = load double, double* %".25"
  %"C_RAnkSag" = call double @"llvm.cos.f64"(double %".26")
  %".28" = getelementptr inbounds double, double* %"q", i64 6
  %".29" = load double, double* %".28"
  %"S_LHipSag" = call double @"llvm.sin.f64"(double %".29")
  %".31" = getelementptr inbounds double, double* %"q", i64 6
  %".32" = load double, double* %".31"
  %"C_LHipSag" = call double @"llvm.cos.f64"(double %".32")
  %".34" = getelementptr inbounds double, double* %"q", i64 7
  %".35" = load double, double* %".34"
  %"S_LKneeSag" = call double @"llvm.sin.f64"(double %".35")
  %".37" = getelementptr inbounds double, double* %"q", i64 7
  %".38" = load double, double* %".37"
  %"C_LKneeSag" = call double @"llvm.cos.f64"(double %".38")
  %".40" = getelementptr inbounds double, double* %"q", i64 8
  %".41" = load double, double* %".40"
  %"S_LAnkSag" = call double @"llvm.sin.f64"(double %".41")
  %".43" = getelementptr inbounds double, double* %"q", i64 8
  %".44" = load double, double* %".43"
  %"C_LAnkSag" = call double @"llvm.cos.f64"(double %".44")
  %".46" = getelementptr inbounds double, double* %"trig", i64 2
  store double %"S_FB_R2", double* %".46"
  %".48" = getelementptr inbounds double, double* %"trig", i64 11
  store double %"C_FB_R2", double* %".48"
  %".50" = getelementptr inbounds double, double* %"trig", i64 3
  store double %"S_RHipSag", double* %".50"
  %".52" = getelementptr inbounds double, double* %"trig", i64 12
  store double %"C_RHipSag", double* %".52"
  %".54" = getelementptr inbounds double, double* %"trig", i64 4
  store double %"S_RKneeSag", double* %".54"
  %".56" = getelementptr inbounds double, double* %"trig", i64 13
  store double %"C_RKneeSag", double* %".56"
  %".58" = getelementptr inbounds double, double* %"trig", i64 5
  store double %"S_RAnkSag", double* %".58"
  %".60" = getelementptr inbounds double, double* %"trig", i64 14
  store double %"C_RAnkSag", double* %".60"
  %".62" = getelementptr inbounds double, double* %"trig", i64 6
  store double %"S_LHipSag", double* %".62"
  %".64" = getelementptr inbounds double, double* %"trig", i64 15
  store double %"C_LHipSag", double* %".64"
  %".66" = getelementptr inbounds double, double* %"trig", i64 7
  store double %"S_LKneeSag", double* %".66"
  %".68" = getelementptr inbounds double, double* %"trig", i64 16
  store double %"C_LKneeSag", double* %".68"
  %".70" = getelementptr inbounds double, double* %"trig", i64 8
  store double %"S_LAnkSag", double* %".70"
  %".72" = getelementptr inbounds double, double* %"trig", i64 17
  store double %"C_LAnkSag", double* %".72"
  ret void
}

declare double @"llvm.sin.f64"(double %".1")

declare double @"llvm.cos.f64"(double %".1")
