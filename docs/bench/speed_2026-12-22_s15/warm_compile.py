# The step kernel's warm front end (AST) and LLVM compile, CPU time: ROOT=tree python warm_compile.py (THREADS=1 for one thread)
import time, os, sys
sys.path.insert(0, os.environ.get("ROOT", "/work/main"))
import taichi as ti
threads = int(os.environ.get("THREADS", "2"))
ti.init(arch=ti.cpu, default_fp=ti.f64, offline_cache=True, log_level=ti.WARN, cfg_optimization=False,
        cpu_max_num_threads=threads, offline_cache_max_size_of_files=1 << 30)
from taichi_slosh import runtime
runtime._config["current"] = ("f64", "cpu")
runtime._memoise_front_end()
import taichi_slosh as ts
from taichi.lang import kernel_impl
orig_launch = kernel_impl.Kernel.launch_kernel
orig_mat = kernel_impl.Kernel.materialize
rec = {}
def launch(self, t_kernel, *args):
    a = time.process_time(); r = orig_launch(self, t_kernel, *args); rec.setdefault("L" + self.func.__name__, time.process_time()-a); return r
def mat(self, *a_, **k_):
    a = time.process_time(); r = orig_mat(self, *a_, **k_); rec.setdefault("M" + self.func.__name__, time.process_time()-a); return r
kernel_impl.Kernel.launch_kernel = launch
kernel_impl.Kernel.materialize = mat
sim = ts.Simulation(ts.load_case("pitch"))
print("threads", threads, "AST %.3f LLVM %.3f" % (rec["Madvance"], rec["Ladvance"]))
