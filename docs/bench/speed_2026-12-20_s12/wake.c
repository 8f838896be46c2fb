#include <pthread.h>
#include <stdio.h>
#include <time.h>
#include <unistd.h>
static pthread_mutex_t m = PTHREAD_MUTEX_INITIALIZER;
static pthread_cond_t c = PTHREAD_COND_INITIALIZER;
static volatile int go = 0; static struct timespec t_set, t_woke;
static double now(){struct timespec t; clock_gettime(CLOCK_MONOTONIC,&t); return t.tv_sec+1e-9*t.tv_nsec;}
static volatile double woke_at;
void* worker(void*a){ for(int k=0;k<50;k++){ pthread_mutex_lock(&m); while(go<=k) pthread_cond_wait(&c,&m); pthread_mutex_unlock(&m); woke_at=now(); } return 0;}
int main(){ pthread_t th; pthread_create(&th,0,worker,0); double sum=0,mx=0;
 for(int k=0;k<50;k++){ usleep(3000); pthread_mutex_lock(&m); double t0=now(); go=k+1; pthread_cond_broadcast(&c); pthread_mutex_unlock(&m);
   // main thread busy for 5 ms like a step
   while(now()-t0<0.005){} double d=woke_at-t0; if(d<0) d=-1; sum+=d; if(d>mx)mx=d; }
 printf("mean wake %.1f us, max %.1f us\n", sum/50*1e6, mx*1e6); return 0;}
